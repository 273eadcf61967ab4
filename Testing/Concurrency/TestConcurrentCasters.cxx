// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Concurrency test of vtkCurvilinearRayCaster: several casters render at once from
// std::threads (each its own grid, or several sharing one read-only grid), each with the
// threaded vtkSMPTools backend inside; meanwhile one caster is re-rendered while its
// grid's points and scalars, its transfer functions and its camera change between frames.
// Every image must equal bit for bit the one rendered beforehand, one caster at a time,
// with the Sequential backend. Run under ThreadSanitizer by scripts/run-sanitizers.sh.
#include "../Fuzz/FuzzCommon.h" // MakeGridFrom

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearRayCaster.h"
#include "vtkCurvilinearSystem.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace
{
using Image = std::vector<float>;

/// A curved n0 x n1 x n2 grid, point array "f" (float or double), cell array "c"; with
/// blanking, every seventh cell hidden.
vtkSmartPointer<vtkStructuredGrid> MakeGrid(int n0, int n1, int n2, bool doubles, bool blanking)
{
  const int type = doubles ? VTK_DOUBLE : VTK_FLOAT;
  auto place = [](double u, double v, double w, double* x)
  {
    // An annular sector: curved, non-convex seen from most directions.
    const double angle = 2.5 * u, radius = 1.0 + v;
    x[0] = radius * std::cos(angle);
    x[1] = radius * std::sin(angle);
    x[2] = w + 0.2 * u * v;
    return 0.5 + 0.5 * std::sin(5.0 * u + 3.0 * w) * std::cos(2.0 * v);
  };
  auto grid = curvilinear_fuzz::MakeGridFrom(n0, n1, n2, type, type, place);
  grid->GetCellData()->AddArray(curvilinear_fuzz::MakeCellRamp(grid, 11));
  if (blanking)
  {
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    ghosts->SetNumberOfTuples(grid->GetNumberOfCells());
    for (vtkIdType n = 0; n < ghosts->GetNumberOfTuples(); ++n)
    {
      ghosts->SetValue(n, n % 7 == 0 ? vtkDataSetAttributes::HIDDENCELL : 0);
    }
    grid->GetCellData()->AddArray(ghosts);
  }
  return grid;
}

vtkSmartPointer<vtkVolumeProperty> MakeProperty(bool shade)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  color->AddRGBPoint(0.5, 0.2, 0.9, 0.3);
  color->AddRGBPoint(1.0, 1.0, 0.3, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.35, 0.0);
  opacity->AddPoint(0.6, 0.4);
  opacity->AddPoint(1.0, 0.9);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.3);
  property->SetShade(shade);
  return property;
}

void Aim(vtkCamera* camera, int view)
{
  camera->SetFocalPoint(0.3, 1.2, 0.5);
  camera->SetPosition(0.3 + 4.0 * std::cos(0.9 * view), 1.2 - 4.0 * std::sin(0.9 * view), 2.5);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(40.0);
}

/// One render job: which grid, array and blend mode, from which views.
struct Job
{
  vtkStructuredGrid* Grid;
  const char* Array;
  int Association;
  int Blend;
  bool Shade;
};

/// Whether an image shows something (a test of blank images would prove nothing).
bool ShowsSomething(const Image& image)
{
  int covered = 0;
  for (std::size_t v = 3; v < image.size(); v += 4)
  {
    covered += image[v] > 0.01f;
  }
  return covered > static_cast<int>(image.size() / 4 / 20);
}

Image Copy(vtkCurvilinearRayCaster* caster)
{
  vtkFloatArray* image = caster->GetImage();
  return Image(image->GetPointer(0), image->GetPointer(0) + image->GetNumberOfValues());
}

/// Renders job from view with a caster of its own (or the one given); false on error.
bool Render(const Job& job, int view, Image& out, vtkCurvilinearRayCaster* reuse = nullptr)
{
  vtkSmartPointer<vtkCurvilinearRayCaster> caster = reuse;
  if (!caster)
  {
    caster = vtkSmartPointer<vtkCurvilinearRayCaster>::New();
  }
  auto property = MakeProperty(job.Shade);
  vtkNew<vtkCamera> camera;
  Aim(camera, view);
  caster->SetInputData(job.Grid);
  caster->SetArrayName(job.Array);
  caster->SetArrayAssociation(job.Association);
  caster->SetBlendMode(job.Blend);
  caster->SetVolumeProperty(property);
  caster->SetCamera(camera);
  caster->SetImageSize(40, 32);
  if (!caster->Render())
  {
    std::cerr << "render failed: " << caster->GetErrorMessage() << "\n";
    return false;
  }
  out = Copy(caster);
  return true;
}

/// The changing scene: step s edits the grid and the property in place, as a simulation
/// handing over new values each time step would, and moves the camera.
class ChangingScene
{
public:
  ChangingScene()
    : Grid(MakeGrid(9, 8, 7, false, false))
    , Property(MakeProperty(true))
  {
  }

  void Step(int s)
  {
    vtkPoints* points = this->Grid->GetPoints();
    vtkDataArray* f = this->Grid->GetPointData()->GetArray("f");
    switch (s % 4)
    {
      case 0: // new scalars, same array
        for (vtkIdType n = 0; n < f->GetNumberOfTuples(); ++n)
        {
          f->SetTuple1(n, 1.0 - f->GetTuple1(n) * (0.9 + 0.01 * s));
        }
        f->Modified();
        break;
      case 1: // the grid moves
        for (vtkIdType n = 0; n < points->GetNumberOfPoints(); ++n)
        {
          double x[3];
          points->GetPoint(n, x);
          x[2] += 0.05 * std::sin(0.3 * n + s);
          points->SetPoint(n, x);
        }
        points->Modified();
        break;
      case 2: // the opacity function changes
        this->Property->GetScalarOpacity()->AddPoint(0.2 + 0.05 * s, 0.3);
        break;
      default: // the colour function changes
        this->Property->GetRGBTransferFunction()->AddRGBPoint(0.25 + 0.02 * s, 0.9, 0.9, 0.2);
    }
    Aim(this->Camera, s % 3);
  }

  bool Render(vtkCurvilinearRayCaster* caster, Image& out)
  {
    caster->SetInputData(this->Grid);
    caster->SetArrayName("f");
    caster->SetVolumeProperty(this->Property);
    caster->SetCamera(this->Camera);
    caster->SetImageSize(36, 30);
    if (!caster->Render())
    {
      std::cerr << "render failed: " << caster->GetErrorMessage() << "\n";
      return false;
    }
    out = Copy(caster);
    return true;
  }

private:
  vtkSmartPointer<vtkStructuredGrid> Grid;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkNew<vtkCamera> Camera;
};
} // namespace

int main()
{
  constexpr int Views = 3, Rounds = 3, Threads = 6, Steps = 12;
  auto own1 = MakeGrid(10, 9, 6, true, false);
  auto own2 = MakeGrid(7, 12, 5, false, true);
  auto shared = MakeGrid(11, 7, 8, false, false);
  const std::vector<Job> jobs = {
    { own1, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkCurvilinearRayCaster::COMPOSITE_BLEND,
      true },
    { own2, "c", vtkDataObject::FIELD_ASSOCIATION_CELLS, vtkCurvilinearRayCaster::COMPOSITE_BLEND,
      false },
    { shared, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS,
      vtkCurvilinearRayCaster::COMPOSITE_BLEND, false },
    { shared, "f", vtkDataObject::FIELD_ASSOCIATION_POINTS,
      vtkCurvilinearRayCaster::MAXIMUM_INTENSITY_BLEND, false },
    { shared, "c", vtkDataObject::FIELD_ASSOCIATION_CELLS, vtkCurvilinearRayCaster::COMPOSITE_BLEND,
      true },
  };

  // References: one caster at a time, Sequential backend.
  if (!vtkSMPTools::SetBackend("Sequential"))
  {
    std::cerr << "cannot select the Sequential backend\n";
    return 1;
  }
  std::vector<std::vector<Image>> expected(jobs.size(), std::vector<Image>(Views));
  for (std::size_t j = 0; j < jobs.size(); ++j)
  {
    for (int view = 0; view < Views; ++view)
    {
      if (!Render(jobs[j], view, expected[j][view]) || !ShowsSomething(expected[j][view]))
      {
        std::cerr << "job " << j << " view " << view << ": no reference image\n";
        return 1;
      }
    }
  }
  std::vector<Image> expectedSteps(Steps);
  {
    ChangingScene scene;
    for (int s = 0; s < Steps; ++s)
    {
      scene.Step(s);
      vtkNew<vtkCurvilinearRayCaster> fresh;
      if (!scene.Render(fresh, expectedSteps[s]) || !ShowsSomething(expectedSteps[s]))
      {
        std::cerr << "step " << s << ": no reference image\n";
        return 1;
      }
    }
  }

  // The same renders at once, each caster with the threaded backend inside.
  const std::string backend = vtkCurvilinearSystem::UseThreadedBackend();
  vtkSMPTools::Initialize(2);
  std::cout << "backend " << backend << ", " << vtkSMPTools::GetEstimatedNumberOfThreads()
            << " threads per caster, " << Threads << " render threads\n";
  std::atomic<int> mismatches(0), failures(0);
  std::vector<std::thread> threads;
  for (int t = 0; t < Threads; ++t)
  {
    threads.emplace_back(
      [&, t]()
      {
        vtkNew<vtkCurvilinearRayCaster> reused; // also re-rendered from view to view
        for (int round = 0; round < Rounds; ++round)
        {
          for (int view = 0; view < Views; ++view)
          {
            const std::size_t j = static_cast<std::size_t>(t + round) % jobs.size();
            Image image;
            if (!Render(jobs[j], view, image, (round % 2) ? reused.Get() : nullptr))
            {
              ++failures;
            }
            else if (image != expected[j][view])
            {
              std::cerr << "thread " << t << ": job " << j << " view " << view << " differs\n";
              ++mismatches;
            }
          }
        }
      });
  }
  threads.emplace_back(
    [&]()
    {
      ChangingScene scene;
      vtkNew<vtkCurvilinearRayCaster> caster;
      for (int s = 0; s < Steps; ++s)
      {
        scene.Step(s);
        Image image;
        if (!scene.Render(caster, image))
        {
          ++failures;
        }
        else if (image != expectedSteps[s])
        {
          std::cerr << "changing scene: step " << s << " differs from a fresh render\n";
          ++mismatches;
        }
      }
    });
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  std::cout << mismatches << " mismatches, " << failures << " failed renders\n";
  return mismatches == 0 && failures == 0 ? 0 : 1;
}
