// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Shared pieces of the fuzz targets: a reader of fuzz bytes, a small curvilinear test grid
// and property, a per-process temporary folder, and the check every render must pass (a
// clear error, or an image without NaN whose alpha is in [0, 1], or an abort once the
// render has run 1.5 s). Test code only; a violated check aborts, which libFuzzer (or the
// corpus replayer) reports as a crash.
#ifndef FuzzCommon_h
#define FuzzCommon_h

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearRayCaster.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStringOutputWindow.h"
#include "vtkStructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace curvilinear_fuzz
{

/// Reads the fuzz input front to back; past its end every read gives zeros.
class Bytes
{
public:
  Bytes(const uint8_t* data, size_t size)
    : Data(data)
    , Size(size)
  {
  }
  uint8_t Byte() { return this->Position < this->Size ? this->Data[this->Position++] : 0; }
  /// A value in [0, count).
  int Pick(int count) { return count > 0 ? this->Byte() % count : 0; }
  bool Flag() { return this->Byte() & 1; }
  /// An element of a fixed table of interesting values.
  template <size_t N>
  double From(const double (&table)[N])
  {
    return table[this->Pick(static_cast<int>(N))];
  }
  /// A double from the next 8 bytes.
  double Raw()
  {
    uint64_t bits = 0;
    for (int b = 0; b < 8; ++b)
    {
      bits |= static_cast<uint64_t>(this->Byte()) << (8 * b);
    }
    double value;
    std::memcpy(&value, &bits, sizeof(value));
    return value;
  }
  size_t Remaining() const { return this->Position < this->Size ? this->Size - this->Position : 0; }
  std::string Rest()
  {
    std::string rest(reinterpret_cast<const char*>(this->Data) + this->Position, this->Remaining());
    this->Position = this->Size;
    return rest;
  }

private:
  const uint8_t* Data;
  size_t Size;
  size_t Position = 0;
};

/// Values that break arithmetic: NaN, infinities, extremes, denormals, signed zeros.
constexpr double Nasty[] = { 0.0, -0.0, 1.0, -1.0, 0.5, 1e-310, -1e-310, 1e-300, 1e300, -1e300,
  1e38, 3.5e38, -3.5e38, 1e6, 1e12, 1e18, HUGE_VAL, -HUGE_VAL, NAN, -NAN, 2.0, 255.0, 1e-9,
  0.999999, 1.000001 };

/// VTK reports problems through its output window; collect them instead of printing.
inline void QuietVTK()
{
  static bool done = false;
  if (!done)
  {
    vtkNew<vtkStringOutputWindow> quiet;
    vtkOutputWindow::SetInstance(quiet);
    done = true;
  }
}

/// A folder of this process for files the targets write; removed at exit.
inline const std::string& TemporaryFolder()
{
  static std::string folder;
  if (folder.empty())
  {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/curvilinear-fuzz-XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (!mkdtemp(buffer.data()))
    {
      std::perror("mkdtemp");
      std::abort();
    }
    folder = buffer.data();
    std::atexit(
      []
      {
        const std::string command = "rm -rf '" + folder + "'";
        if (std::system(command.c_str()) != 0)
        {
          std::fprintf(stderr, "could not remove %s\n", folder.c_str());
        }
      });
  }
  return folder;
}

inline void WriteFile(const std::string& path, const std::string& bytes)
{
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file || std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size() ||
    std::fclose(file))
  {
    std::perror(path.c_str());
    std::abort();
  }
}

/**
 * An n0 x n1 x n2 grid: place(u, v, w, x) sets the coordinates x of point (i, j, k) and
 * returns its value of the point array "f" (the active scalars), with u, v, w = i, j, k
 * scaled to [0, 1]. Points and "f" are stored as pointType and valueType (VTK_FLOAT,
 * VTK_DOUBLE, VTK_INT, ...). Shared by the fuzz, memory and concurrency tests.
 */
template <typename Place>
vtkSmartPointer<vtkStructuredGrid> MakeGridFrom(
  int n0, int n1, int n2, int pointType, int valueType, Place&& place)
{
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(n0, n1, n2);
  vtkNew<vtkPoints> points;
  points->SetDataType(pointType);
  points->SetNumberOfPoints(static_cast<vtkIdType>(n0) * n1 * n2);
  vtkSmartPointer<vtkDataArray> f;
  f.TakeReference(vtkDataArray::CreateDataArray(valueType));
  f->SetName("f");
  f->SetNumberOfTuples(points->GetNumberOfPoints());
  vtkIdType id = 0;
  for (int k = 0; k < n2; ++k)
  {
    for (int j = 0; j < n1; ++j)
    {
      for (int i = 0; i < n0; ++i, ++id)
      {
        double x[3];
        f->SetTuple1(id, place(i / (n0 - 1.0), j / (n1 - 1.0), k / (n2 - 1.0), x));
        points->SetPoint(id, x);
      }
    }
  }
  grid->SetPoints(points);
  grid->GetPointData()->SetScalars(f);
  return grid;
}

/// Cell array "c" for the grid: cell n has ((n mod period) / (period - 1)).
inline vtkSmartPointer<vtkFloatArray> MakeCellRamp(vtkStructuredGrid* grid, int period)
{
  auto c = vtkSmartPointer<vtkFloatArray>::New();
  c->SetName("c");
  c->SetNumberOfTuples(grid->GetNumberOfCells());
  for (vtkIdType n = 0; n < c->GetNumberOfTuples(); ++n)
  {
    c->SetValue(n, static_cast<float>((n % period) / (period - 1.0)));
  }
  return c;
}

/// A gently curved nx x ny x nz grid on [0,1]^3 with point array "f" and cell array "c".
inline vtkSmartPointer<vtkStructuredGrid> MakeTestGrid(int nx, int ny, int nz)
{
  auto place = [](double u, double v, double w, double* x)
  {
    x[0] = u + 0.1 * std::sin(3.0 * v);
    x[1] = v + 0.1 * u * w;
    x[2] = w + 0.05 * u * v;
    return static_cast<float>(0.5 + 0.5 * std::sin(4.0 * u + 2.0 * v - w));
  };
  auto grid = MakeGridFrom(nx, ny, nz, VTK_DOUBLE, VTK_FLOAT, place);
  grid->GetCellData()->SetScalars(MakeCellRamp(grid, 7));
  return grid;
}

/// Colour and opacity over [0, 1], neither trivial nor opaque.
inline vtkSmartPointer<vtkVolumeProperty> MakeTestProperty()
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.0, 0.0, 1.0);
  color->AddRGBPoint(0.5, 0.0, 1.0, 0.0);
  color->AddRGBPoint(1.0, 1.0, 0.0, 0.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.3, 0.2);
  opacity->AddPoint(1.0, 0.9);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.2);
  property->SetInterpolationTypeToLinear();
  return property;
}

/// A camera looking at the unit cube from outside.
inline vtkSmartPointer<vtkCamera> MakeTestCamera()
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(2.5, -1.5, 2.0);
  camera->SetFocalPoint(0.5, 0.5, 0.5);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(35.0);
  return camera;
}

[[noreturn]] inline void Violation(const std::string& what)
{
  std::fprintf(stderr, "FUZZ CHECK FAILED: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// What a render came to.
enum class Outcome
{
  Rendered,
  Failed, // with an error message
  Aborted // by the time limit (and by nothing else): valid settings asking for much work
};

/**
 * A render's time limit. Settings may validly ask for seconds of work per pixel (a tiny
 * step, the report's nearest-point search), and a target renders up to four times per
 * input, while libFuzzer takes 10 s for a hang; longer renders are aborted.
 */
constexpr std::chrono::milliseconds RenderTimeLimit(1500);

/// Aborts the caster's render once it has run RenderTimeLimit, from its own thread.
class Watchdog
{
public:
  explicit Watchdog(vtkCurvilinearRayCaster* caster)
    : Thread(
        [this, caster]()
        {
          std::unique_lock<std::mutex> lock(this->Mutex);
          auto deadline = std::chrono::steady_clock::now() + RenderTimeLimit;
          // Asks again until the render returns: a render clears the flag when it starts.
          while (!this->Finished.wait_until(lock, deadline, [this]() { return this->Done; }))
          {
            caster->AbortRenderOn();
            this->Fired = true;
            deadline += std::chrono::milliseconds(100);
          }
        })
  {
  }
  ~Watchdog()
  {
    if (this->Thread.joinable())
    {
      this->Stop();
    }
  }

  /// Ends the watch once the render has returned; returns whether it asked for an abort.
  bool Stop()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Done = true;
    }
    this->Finished.notify_one();
    this->Thread.join();
    return this->Fired;
  }

private:
  std::mutex Mutex;
  std::condition_variable Finished;
  bool Done = false;
  bool Fired = false;
  std::thread Thread; // last: it starts once the members it uses exist
};

/**
 * Renders and checks the outcome: a failed render must say why; a successful one must
 * give ImageSize pixels of finite premultiplied RGBA with alpha in [0, 1] (and, when
 * colorsInUnitRange, colour in [0, alpha]). A render longer than RenderTimeLimit is
 * aborted and reported on stderr.
 */
inline Outcome RenderAndCheck(vtkCurvilinearRayCaster* caster, bool colorsInUnitRange)
{
  const auto start = std::chrono::steady_clock::now();
  Watchdog watchdog(caster);
  const bool rendered = caster->Render();
  const bool timedOut = watchdog.Stop();
  if (!rendered)
  {
    if (caster->GetErrorMessage().empty())
    {
      Violation("Render() failed without an error message");
    }
    if (caster->GetErrorMessage() == "the render was aborted")
    {
      if (!timedOut)
      {
        Violation("the render was aborted, but nobody asked it to");
      }
      const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
      std::fprintf(stderr, "fuzz: a render was aborted after %.2f s\n", took.count());
      return Outcome::Aborted;
    }
    return Outcome::Failed;
  }
  const int* size = caster->GetImageSize();
  vtkFloatArray* image = caster->GetImage();
  if (caster->GetFragmentOutput())
  {
    return Outcome::Rendered;
  }
  if (image->GetNumberOfComponents() != 4 ||
    image->GetNumberOfTuples() != static_cast<vtkIdType>(size[0]) * size[1])
  {
    Violation("image has the wrong size");
  }
  const float* rgba = image->GetPointer(0);
  for (vtkIdType p = 0; p < image->GetNumberOfTuples(); ++p, rgba += 4)
  {
    const float a = rgba[3];
    if (!std::isfinite(rgba[0]) || !std::isfinite(rgba[1]) || !std::isfinite(rgba[2]) ||
      !(a >= 0.0f && a <= 1.0f))
    {
      Violation("pixel " + std::to_string(p) + " is (" + std::to_string(rgba[0]) + ", " +
        std::to_string(rgba[1]) + ", " + std::to_string(rgba[2]) + ", " + std::to_string(a) + ")");
    }
    for (int c = 0; colorsInUnitRange && c < 3; ++c)
    {
      if (!(rgba[c] >= 0.0f && rgba[c] <= a * 1.0001f + 1e-6f))
      {
        Violation("pixel " + std::to_string(p) + " has colour " + std::to_string(rgba[c]) +
          " outside [0, alpha = " + std::to_string(a) + "]");
      }
    }
  }
  return Outcome::Rendered;
}

/// Whether two casters' last images are equal bit for bit.
inline bool SameImage(vtkCurvilinearRayCaster* a, vtkCurvilinearRayCaster* b)
{
  vtkFloatArray* x = a->GetImage();
  vtkFloatArray* y = b->GetImage();
  return x->GetNumberOfValues() == y->GetNumberOfValues() &&
    std::memcmp(x->GetPointer(0), y->GetPointer(0), sizeof(float) * x->GetNumberOfValues()) == 0;
}

} // namespace curvilinear_fuzz

#endif
