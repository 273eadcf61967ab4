// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Shared pieces of the vtkCurvilinearVolumeMapper tests: the example scene (grid from
// vtkTerrainPlumeSource, camera and transfer functions from a scene file), a 400 x 400
// window with the mapper in it, window read-back, the caster's own image for the same
// view, and image comparisons. Test code only.
#ifndef CurvilinearMapperTestUtilities_h
#define CurvilinearMapperTestUtilities_h

#include "vtkCamera.h"
#include "vtkCurvilinearRayCaster.h"
#include "vtkCurvilinearScene.h"
#include "vtkCurvilinearVolumeMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkTerrainPlumeSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace mapper_test
{
constexpr int WindowSize = 400;

/// The value following --scene on the command line (empty if absent).
inline std::string SceneArgument(int argc, char* argv[])
{
  for (int a = 1; a + 1 < argc; ++a)
  {
    if (std::string(argv[a]) == "--scene")
    {
      return argv[a + 1];
    }
  }
  return std::string();
}

/// Reads the scene file named by --scene (camera, transfer functions, background).
inline vtkSmartPointer<vtkCurvilinearScene> LoadScene(int argc, char* argv[])
{
  const std::string path = SceneArgument(argc, argv);
  if (path.empty())
  {
    std::cerr << "missing --scene SCENE.json\n";
    return nullptr;
  }
  auto scene = vtkSmartPointer<vtkCurvilinearScene>::New();
  if (!scene->ReadFile(path))
  {
    std::cerr << "cannot read scene '" << path << "': " << scene->GetErrorMessage() << "\n";
    return nullptr;
  }
  return scene;
}

/// The example grid (default vtkTerrainPlumeSource, array "conc"), as the scene file's.
inline vtkSmartPointer<vtkStructuredGrid> MakePlume()
{
  vtkNew<vtkTerrainPlumeSource> source;
  source->Update();
  return source->GetOutput();
}

inline void CopyCamera(vtkCamera* from, vtkCamera* to)
{
  to->SetPosition(from->GetPosition());
  to->SetFocalPoint(from->GetFocalPoint());
  to->SetViewUp(from->GetViewUp());
  to->SetViewAngle(from->GetViewAngle());
  to->SetParallelProjection(from->GetParallelProjection());
  to->SetParallelScale(from->GetParallelScale());
}

/// Failed checks, each printed: check(condition, "what it means"), then check.Ok.
struct Checks
{
  bool Ok = true;
  void operator()(bool condition, const char* what)
  {
    if (!condition)
    {
      std::cerr << "FAILED: " << what << "\n";
      this->Ok = false;
    }
  }
};

/// A window with one renderer holding the mapper's volume, set up from the scene.
struct View
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkCurvilinearVolumeMapper> Mapper;
  vtkSmartPointer<vtkCurvilinearScene> Scene;
  vtkSmartPointer<vtkStructuredGrid> Grid;

  /// The example grid seen as the scene file named by --scene says; false (the reason
  /// printed) when the scene cannot be read.
  bool SetupExample(int argc, char* argv[])
  {
    this->Scene = LoadScene(argc, argv);
    if (!this->Scene)
    {
      return false;
    }
    this->Grid = MakePlume();
    this->Setup(this->Scene, this->Grid);
    return true;
  }

  void Setup(vtkCurvilinearScene* scene, vtkStructuredGrid* grid, int size = WindowSize)
  {
    this->Window->SetSize(size, size);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(const_cast<double*>(scene->GetBackground()));
    this->Mapper->SetInputData(grid);
    this->Mapper->SetScalarModeToUsePointFieldData();
    this->Mapper->SelectScalarArray(scene->GetArrayName().c_str());
    this->Mapper->SetSampleDistance(scene->GetSampleDistance());
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(scene->GetVolumeProperty());
    this->Renderer->AddVolume(this->Volume);
    CopyCamera(scene->GetCamera(), this->Renderer->GetActiveCamera());
    this->Renderer->ResetCameraClippingRange();
  }
};

/// RGB of the window's last frame in [0, 1], row 0 at the bottom.
inline std::vector<float> ReadWindow(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  vtkUnsignedCharArray* bytes =
    vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  std::vector<float> rgb(static_cast<std::size_t>(bytes->GetNumberOfValues()));
  for (std::size_t n = 0; n < rgb.size(); ++n)
  {
    rgb[n] = bytes->GetValue(static_cast<vtkIdType>(n)) / 255.0f;
  }
  return rgb;
}

/// A caster set up like the scene, with the renderer's camera (clipping range included).
inline void SetupCaster(vtkCurvilinearRayCaster* caster, vtkCurvilinearScene* scene,
  vtkStructuredGrid* grid, vtkCamera* camera, int width, int height)
{
  caster->SetInputData(grid);
  caster->SetArrayName(scene->GetArrayName().c_str());
  caster->SetArrayAssociation(scene->GetArrayAssociation());
  caster->SetVolumeProperty(scene->GetVolumeProperty());
  caster->SetCamera(camera);
  caster->SetImageSize(width, height);
  caster->SetSampleDistance(scene->GetSampleDistance());
  caster->SetNearPlaneDistance(camera->GetClippingRange()[0]);
}

/// Premultiplied RGBA composited over a background: RGB in [0, 1].
inline std::vector<float> Composite(vtkFloatArray* rgba, const double background[3])
{
  const vtkIdType n = rgba->GetNumberOfTuples();
  std::vector<float> rgb(static_cast<std::size_t>(3 * n));
  const float* p = rgba->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgb[3 * i + c] = static_cast<float>(p[4 * i + c] + (1.0 - p[4 * i + 3]) * background[c]);
    }
  }
  return rgb;
}

struct Difference
{
  double Max = 0.0;
  double Rmse = 0.0;
  long long Over = 0; // values differing by more than the threshold given to Compare
  long long Values = 0;
};

/// Per-value comparison of two RGB images, optionally restricted to a pixel mask.
inline Difference Compare(const std::vector<float>& a, const std::vector<float>& b,
  double threshold, const std::vector<char>* mask = nullptr)
{
  Difference d;
  double sum = 0.0;
  for (std::size_t n = 0; n < a.size() && n < b.size(); ++n)
  {
    if (mask && !(*mask)[n / 3])
    {
      continue;
    }
    const double e = std::fabs(static_cast<double>(a[n]) - b[n]);
    d.Max = std::max(d.Max, e);
    sum += e * e;
    d.Over += e > threshold ? 1 : 0;
    ++d.Values;
  }
  d.Rmse = d.Values ? std::sqrt(sum / d.Values) : 0.0;
  return d;
}

inline void Print(const char* label, const Difference& d)
{
  std::printf("%s: max %.2f/255, RMSE %.3f/255, %lld of %lld values over threshold\n", label,
    255.0 * d.Max, 255.0 * d.Rmse, d.Over, d.Values);
}

/**
 * A stricter check than vtkRegressionTestImage, whose image difference ignores any pixel
 * whose channels differ by less than about 35 levels in all (vtkImageDifference's
 * threshold), so that for instance the shaded and the unshaded plume pass against each
 * other's baseline. The window must match the baseline given with -V, or one of its
 * alternates (_1, _2, ...), within an RMSE of 1/255 and a largest difference of 8/255 per
 * channel. Returns true when there is no -V (the image test is not run).
 */
inline bool StrictBaselineCheck(int argc, char* argv[], vtkRenderWindow* window)
{
  std::string baseline;
  for (int a = 1; a + 1 < argc; ++a)
  {
    if (std::string(argv[a]) == "-V")
    {
      baseline = argv[a + 1];
    }
  }
  if (baseline.empty())
  {
    return true;
  }
  const std::vector<float> rgb = ReadWindow(window);
  const int* size = window->GetSize();
  const std::string stem = baseline.substr(0, baseline.size() - 4);
  for (int alternate = 0; alternate < 10; ++alternate)
  {
    const std::string path = alternate ? stem + "_" + std::to_string(alternate) + ".png" : baseline;
    if (!vtksys::SystemTools::FileExists(path))
    {
      break;
    }
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    vtkDataArray* values = image->GetPointData()->GetScalars();
    if (dims[0] != size[0] || dims[1] != size[1] || !values || values->GetNumberOfComponents() < 3)
    {
      continue;
    }
    std::vector<float> expected(rgb.size());
    for (vtkIdType p = 0; p < static_cast<vtkIdType>(expected.size() / 3); ++p)
    {
      for (int c = 0; c < 3; ++c)
      {
        expected[3 * p + c] = static_cast<float>(values->GetComponent(p, c) / 255.0);
      }
    }
    const Difference d = Compare(rgb, expected, 8.0 / 255.0);
    std::printf("strict comparison with %s: ", vtksys::SystemTools::GetFilenameName(path).c_str());
    Print("window vs baseline", d);
    if (d.Over == 0 && d.Rmse <= 1.0 / 255.0)
    {
      return true;
    }
  }
  std::cerr << "FAILED: the window differs from every baseline by more than RMSE 1/255 or "
               "8/255 in one channel\n";
  return false;
}
} // namespace mapper_test

#endif
