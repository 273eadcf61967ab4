// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// cvfloor: the regular-grid floor of issue 12, what a plain march of a regular grid costs.
//
//   cvfloor SCENE.json --samples N [--threads N] [--repeats R] [--early-termination T]
//           [--json OUT.json] [--png OUT.png]
//
// The scene's point array is copied, in i, j, k order, into a regular float array of the
// grid's dimensions over the grid's bounding box: the floor measures the cost of a march,
// not an image anyone compares. The rays are cvrender's (same camera and image size, one
// per pixel through its centre), clipped to the box; N samples in all are shared out over
// the rays in proportion to their length inside the box, and each ray takes its share at
// equal steps (segment midpoints), trilinearly interpolated, composited front to back.
// Two arithmetics are timed, each the best of R frames, alternating:
//   double exact: double throughout, the transfer functions evaluated exactly (piecewise
//     linear, binary search) and VTK's opacity correction with expm1/log1p, as ours is;
//   float + table: float throughout, colour and corrected opacity from a 1024-entry table
//     (built once, for the frame's mean step), as a fixed-step mapper does.
// A frame is: rays made and clipped, samples shared out, rays marched. Prints the frame
// time and nanoseconds per sample per thread (frame time x threads / samples marched).
// A benchmark, not part of the renderer: it shares no code with the ray-casting core.
#include "vtkCurvilinearImageWriter.h"
#include "vtkCurvilinearScene.h"
#include "vtkCurvilinearSystem.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStringOutputWindow.h"
#include "vtkStructuredGrid.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
int Fail(const std::string& message)
{
  std::cerr << "cvfloor: error: " << message << "\n";
  return 1;
}

const char* Usage = "usage: cvfloor SCENE.json --samples N [--threads N] [--repeats R]\n"
                    "         [--early-termination T] [--json OUT.json] [--png OUT.png]\n";

/// The scene's scalars on a regular lattice of the grid's dimensions over its bounding box.
struct Volume
{
  int Dims[3] = { 0, 0, 0 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Range[2] = { 0.0, 0.0 };
  std::vector<float> Values;
};

/// Copies the point array (point i, j, k of the grid becomes lattice point i, j, k).
std::string LoadVolume(vtkCurvilinearScene* scene, Volume& volume)
{
  vtkStructuredGrid* grid = scene->GetGrid();
  if (scene->GetArrayAssociation() != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return "the floor marches point data; the scene's array is cell data";
  }
  vtkDataArray* array = grid->GetPointData()->GetArray(scene->GetArrayName().c_str());
  if (!array)
  {
    array = grid->GetPointData()->GetScalars();
  }
  if (!array || array->GetNumberOfComponents() != 1)
  {
    return "the scene's point array is missing or has more than one component";
  }
  grid->GetDimensions(volume.Dims);
  double bounds[6];
  grid->GetBounds(bounds);
  for (int c = 0; c < 3; ++c)
  {
    if (volume.Dims[c] < 2 || !(bounds[2 * c + 1] > bounds[2 * c]))
    {
      return "the grid must have at least two points and an extent along each axis";
    }
    volume.Origin[c] = bounds[2 * c];
    volume.Spacing[c] = (bounds[2 * c + 1] - bounds[2 * c]) / (volume.Dims[c] - 1);
  }
  const vtkIdType n = array->GetNumberOfTuples();
  volume.Values.resize(n);
  for (vtkIdType p = 0; p < n; ++p)
  {
    volume.Values[p] = static_cast<float>(array->GetComponent(p, 0));
  }
  const auto extremes = std::minmax_element(volume.Values.begin(), volume.Values.end());
  volume.Range[0] = *extremes.first;
  volume.Range[1] = *extremes.second;
  return std::string();
}

/// One pixel's ray in the lattice's index space; t stays a world distance.
struct Ray
{
  double Origin[3];
  double Direction[3];
  double Start = 0.0;
  double Length = 0.0; // inside the box; 0 for a ray that misses it
  double Step = 0.0;
  long long Samples = 0;
};

/// cvrender's rays (Docs/scene-format.md, "camera"), row 0 at the bottom as in its image.
class RayMaker
{
public:
  RayMaker(vtkCamera* camera, const int size[2], const Volume& volume)
    : Width(size[0])
    , Height(size[1])
    , Lattice(volume)
  {
    camera->GetPosition(this->Eye);
    double focal[3], up[3];
    camera->GetFocalPoint(focal);
    camera->GetViewUp(up);
    for (int c = 0; c < 3; ++c)
    {
      this->Forward[c] = focal[c] - this->Eye[c];
    }
    Normalize(this->Forward);
    const double along = Dot(up, this->Forward);
    for (int c = 0; c < 3; ++c)
    {
      this->Up[c] = up[c] - along * this->Forward[c];
    }
    Normalize(this->Up);
    this->Right[0] = this->Forward[1] * this->Up[2] - this->Forward[2] * this->Up[1];
    this->Right[1] = this->Forward[2] * this->Up[0] - this->Forward[0] * this->Up[2];
    this->Right[2] = this->Forward[0] * this->Up[1] - this->Forward[1] * this->Up[0];
    this->Parallel = camera->GetParallelProjection() != 0;
    this->HalfHeight = this->Parallel
      ? camera->GetParallelScale()
      : std::tan(0.5 * camera->GetViewAngle() * std::acos(-1.0) / 180.0);
  }

  /// The ray of pixel `pixel` (bottom row first), clipped to the box.
  void Make(vtkIdType pixel, Ray& ray) const
  {
    const double x = 2.0 * (pixel % this->Width + 0.5) / this->Width - 1.0;
    const double y = 2.0 * (pixel / this->Width + 0.5) / this->Height - 1.0;
    const double across = x * this->HalfHeight * this->Width / this->Height;
    const double upward = y * this->HalfHeight;
    double origin[3], direction[3];
    for (int c = 0; c < 3; ++c)
    {
      const double offset = across * this->Right[c] + upward * this->Up[c];
      origin[c] = this->Eye[c] + (this->Parallel ? offset : 0.0);
      direction[c] = this->Forward[c] + (this->Parallel ? 0.0 : offset);
    }
    Normalize(direction);
    for (int c = 0; c < 3; ++c)
    {
      ray.Origin[c] = (origin[c] - this->Lattice.Origin[c]) / this->Lattice.Spacing[c];
      ray.Direction[c] = direction[c] / this->Lattice.Spacing[c];
    }
    this->Clip(ray);
  }

  int Pixels() const { return this->Width * this->Height; }

private:
  static double Dot(const double a[3], const double b[3])
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
  static void Normalize(double v[3])
  {
    const double length = std::sqrt(Dot(v, v));
    for (int c = 0; c < 3; ++c)
    {
      v[c] /= length;
    }
  }

  /// Slab test against [0, dims - 1] on each axis, in front of the camera only.
  void Clip(Ray& ray) const
  {
    double enter = 0.0, leave = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 3; ++c)
    {
      const double high = this->Lattice.Dims[c] - 1.0;
      if (ray.Direction[c] == 0.0)
      {
        if (ray.Origin[c] < 0.0 || ray.Origin[c] > high)
        {
          leave = -1.0;
        }
        continue;
      }
      const double a = -ray.Origin[c] / ray.Direction[c];
      const double b = (high - ray.Origin[c]) / ray.Direction[c];
      enter = std::max(enter, std::min(a, b));
      leave = std::min(leave, std::max(a, b));
    }
    ray.Start = enter;
    ray.Length = leave > enter ? leave - enter : 0.0;
  }

  int Width, Height;
  const Volume& Lattice;
  double Eye[3], Forward[3], Up[3], Right[3];
  bool Parallel;
  double HalfHeight;
};

/**
 * Gives each ray its share of `samples` in proportion to its length in the box, rounding
 * the running total so that the shares add up to exactly `samples`. Serial, so that the
 * shares do not depend on the thread count. Returns the mean step.
 */
double ShareOut(std::vector<Ray>& rays, long long samples)
{
  double total = 0.0;
  for (const Ray& ray : rays)
  {
    total += ray.Length;
  }
  double running = 0.0;
  long long given = 0;
  for (Ray& ray : rays)
  {
    running += ray.Length;
    const long long upTo = total > 0.0 ? std::llround(samples * (running / total)) : 0;
    ray.Samples = upTo - given;
    ray.Step = ray.Samples > 0 ? ray.Length / ray.Samples : 0.0;
    given = upTo;
  }
  return total / samples;
}

/// y(x) with N channels, linear between sorted nodes (a repeated x is a step), constant
/// beyond the ends: what the scene format's transfer functions are.
template <int N>
struct PiecewiseLinear
{
  std::vector<double> X;
  std::vector<std::array<double, N>> Y;

  std::array<double, N> operator()(double s) const
  {
    if (!(s > this->X.front()))
    {
      return this->Y.front();
    }
    if (s >= this->X.back())
    {
      return this->Y.back();
    }
    const std::size_t high = std::upper_bound(this->X.begin(), this->X.end(), s) - this->X.begin();
    const std::size_t low = high - 1;
    const double f = (s - this->X[low]) / (this->X[high] - this->X[low]);
    std::array<double, N> result;
    for (int c = 0; c < N; ++c)
    {
      result[c] = this->Y[low][c] + f * (this->Y[high][c] - this->Y[low][c]);
    }
    return result;
  }
};

/// The double-exact variant's transfer functions: colour and opacity at any scalar.
class ExactTransfer
{
public:
  /// The nodes of the property's component 0 (the scene format's are linear in RGB).
  explicit ExactTransfer(vtkVolumeProperty* property)
  {
    vtkColorTransferFunction* color = property->GetRGBTransferFunction(0);
    for (int n = 0; n < color->GetSize(); ++n)
    {
      double node[6];
      color->GetNodeValue(n, node);
      this->Color.X.push_back(node[0]);
      this->Color.Y.push_back({ node[1], node[2], node[3] });
    }
    vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
    for (int n = 0; n < opacity->GetSize(); ++n)
    {
      double node[4];
      opacity->GetNodeValue(n, node);
      this->Opacity.X.push_back(node[0]);
      this->Opacity.Y.push_back({ node[1] });
    }
    this->UnitDistance = property->GetScalarOpacityUnitDistance(0);
  }

  /// Premultiplied colour and alpha of a sample of length `step`.
  void Sample(double s, double step, double out[4]) const
  {
    const double a = this->Opacity(s)[0];
    const double alpha = a >= 1.0 ? 1.0 : -std::expm1(step / this->UnitDistance * std::log1p(-a));
    const std::array<double, 3> rgb = this->Color(s);
    out[0] = alpha * rgb[0];
    out[1] = alpha * rgb[1];
    out[2] = alpha * rgb[2];
    out[3] = alpha;
  }

  /// A ray's samples all have its step: the shader the marcher calls per sample.
  struct Shader
  {
    const ExactTransfer& Transfer;
    double Step;
    void operator()(double s, double out[4]) const { this->Transfer.Sample(s, this->Step, out); }
  };
  Shader ForRay(double step) const { return Shader{ *this, step }; }

private:
  PiecewiseLinear<3> Color;
  PiecewiseLinear<1> Opacity;
  double UnitDistance = 1.0;
};

/**
 * The float variant's transfer functions: 1024 premultiplied RGBA entries over the data's
 * range, looked up at the nearest entry. Their opacity is corrected once for the frame's
 * mean step, so a ray whose step differs (its share rounded to whole samples) gets a
 * slightly wrong opacity: the price a fixed-step table pays, and no concern of a floor.
 */
class TableTransfer
{
public:
  static constexpr int Entries = 1024;

  TableTransfer(const ExactTransfer& exact, const double range[2], double step)
    : Low(static_cast<float>(range[0]))
    , Scale(range[1] > range[0] ? static_cast<float>((Entries - 1) / (range[1] - range[0])) : 0.f)
    , Table(Entries)
  {
    for (int e = 0; e < Entries; ++e)
    {
      double rgba[4];
      exact.Sample(range[0] + e * (range[1] - range[0]) / (Entries - 1), step, rgba);
      for (int c = 0; c < 4; ++c)
      {
        this->Table[e][c] = static_cast<float>(rgba[c]);
      }
    }
  }

  struct Shader
  {
    const TableTransfer& Transfer;
    void operator()(float s, float out[4]) const
    {
      // Clamped before the conversion, which a NaN would make undefined.
      const float x = (s - this->Transfer.Low) * this->Transfer.Scale + 0.5f;
      const int e = x >= 0.f ? (x < Entries - 1 ? static_cast<int>(x) : Entries - 1) : 0;
      const std::array<float, 4>& entry = this->Transfer.Table[e];
      out[0] = entry[0];
      out[1] = entry[1];
      out[2] = entry[2];
      out[3] = entry[3];
    }
  };
  /// The table is for the mean step whatever the ray's (see the class comment).
  Shader ForRay(double) const { return Shader{ *this }; }

private:
  float Low, Scale;
  std::vector<std::array<float, 4>> Table;
};

/// Trilinear interpolation of the lattice at index-space point p, in Real arithmetic.
template <typename Real>
Real Trilinear(const Volume& volume, const Real p[3])
{
  int cell[3];
  Real f[3];
  for (int c = 0; c < 3; ++c)
  {
    const Real x = std::min(std::max(p[c], Real(0)), Real(volume.Dims[c] - 1));
    cell[c] = std::min(static_cast<int>(x), volume.Dims[c] - 2);
    f[c] = x - cell[c];
  }
  const std::ptrdiff_t dx = 1, dy = volume.Dims[0], dz = dy * volume.Dims[1];
  const float* v = volume.Values.data() + cell[0] + dy * cell[1] + dz * cell[2];
  const auto lerp = [](Real a, Real b, Real t) { return a + t * (b - a); };
  const Real y0 = lerp(lerp(v[0], v[dx], f[0]), lerp(v[dy], v[dy + dx], f[0]), f[1]);
  const Real y1 =
    lerp(lerp(v[dz], v[dz + dx], f[0]), lerp(v[dz + dy], v[dz + dy + dx], f[0]), f[1]);
  return lerp(y0, y1, f[2]);
}

/// Marches rays [first, last) in Real arithmetic with a transfer function's shader.
template <typename Real, typename Transfer>
class Marcher
{
public:
  Marcher(const Volume& volume, const std::vector<Ray>& rays, const Transfer& transfer,
    double termination, float* image)
    : Lattice(volume)
    , Rays(rays)
    , Shading(transfer)
    , Termination(static_cast<Real>(termination))
    , Image(image)
  {
  }

  void operator()(vtkIdType first, vtkIdType last)
  {
    long long& marched = this->Marched.Local();
    for (vtkIdType r = first; r < last; ++r)
    {
      marched += this->March(this->Rays[r], this->Image + 4 * r);
    }
  }

  long long MarchedSamples()
  {
    long long sum = 0;
    for (long long count : this->Marched)
    {
      sum += count;
    }
    return sum;
  }

private:
  /// Composites a ray's samples front to back into `pixel`; returns how many it took.
  long long March(const Ray& ray, float* pixel) const
  {
    const auto shade = this->Shading.ForRay(ray.Step);
    Real p[3], step[3];
    for (int c = 0; c < 3; ++c)
    {
      p[c] = static_cast<Real>(ray.Origin[c] + (ray.Start + 0.5 * ray.Step) * ray.Direction[c]);
      step[c] = static_cast<Real>(ray.Step * ray.Direction[c]);
    }
    Real rgba[4] = { 0, 0, 0, 0 };
    long long k = 0;
    for (; k < ray.Samples && rgba[3] < this->Termination; ++k)
    {
      Real sample[4];
      shade(Trilinear(this->Lattice, p), sample);
      const Real light = Real(1) - rgba[3];
      for (int c = 0; c < 4; ++c)
      {
        rgba[c] += light * sample[c];
      }
      for (int c = 0; c < 3; ++c)
      {
        p[c] += step[c];
      }
    }
    for (int c = 0; c < 4; ++c)
    {
      pixel[c] = static_cast<float>(rgba[c]);
    }
    return k;
  }

  const Volume& Lattice;
  const std::vector<Ray>& Rays;
  const Transfer& Shading;
  const Real Termination;
  float* Image;
  vtkSMPThreadLocal<long long> Marched{ 0 };
};

/// Rays made and clipped (in parallel), samples shared out (serially).
double MakeRays(const RayMaker& maker, long long samples, std::vector<Ray>& rays)
{
  rays.resize(maker.Pixels());
  vtkSMPTools::For(0, maker.Pixels(),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType pixel = first; pixel < last; ++pixel)
      {
        maker.Make(pixel, rays[pixel]);
      }
    });
  return ShareOut(rays, samples);
}

struct Timing
{
  double Best = std::numeric_limits<double>::infinity();
  long long Samples = 0;
};

/// One timed frame of one variant into `image`.
template <typename Real, typename Transfer>
void Frame(const RayMaker& maker, const Volume& volume, const Transfer& transfer, long long samples,
  double termination, std::vector<Ray>& rays, vtkFloatArray* image, Timing& timing)
{
  const auto start = std::chrono::steady_clock::now();
  MakeRays(maker, samples, rays);
  Marcher<Real, Transfer> marcher(volume, rays, transfer, termination, image->GetPointer(0));
  vtkSMPTools::For(0, static_cast<vtkIdType>(rays.size()), marcher);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  timing.Best = std::min(timing.Best, elapsed.count());
  timing.Samples = marcher.MarchedSamples();
}

/// The image in two numbers: the fraction of pixels with alpha above 1/255, and the mean
/// alpha (summed in pixel order, so that the same image gives the same bits).
void Summarize(vtkFloatArray* image, double& coverage, double& meanAlpha)
{
  const vtkIdType pixels = image->GetNumberOfTuples();
  vtkIdType covered = 0;
  double sum = 0.0;
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    const float alpha = image->GetValue(4 * p + 3);
    covered += alpha > 1.0f / 255.0f;
    sum += alpha;
  }
  coverage = static_cast<double>(covered) / pixels;
  meanAlpha = sum / pixels;
}

double LargestDifference(vtkFloatArray* a, vtkFloatArray* b)
{
  double largest = 0.0;
  for (vtkIdType n = 0; n < a->GetNumberOfValues(); ++n)
  {
    largest = std::max(largest, std::fabs(static_cast<double>(a->GetValue(n)) - b->GetValue(n)));
  }
  return largest;
}

double NanosecondsPerSample(const Timing& timing, int threads)
{
  return timing.Samples > 0 ? 1e9 * timing.Best * threads / timing.Samples : 0.0;
}

std::string VariantJson(const Timing& timing, int threads, vtkFloatArray* image)
{
  double coverage, meanAlpha;
  Summarize(image, coverage, meanAlpha);
  std::ostringstream out;
  out.precision(17);
  out << "{\"samples\": " << timing.Samples << ", \"frame_s\": " << timing.Best
      << ", \"ns_per_sample_thread\": " << NanosecondsPerSample(timing, threads)
      << ", \"coverage\": " << coverage << ", \"mean_alpha\": " << meanAlpha << "}";
  return out.str();
}

bool ParseInteger(const std::string& text, long long low, long long high, long long& value)
{
  char* end = nullptr;
  value = std::strtoll(text.c_str(), &end, 10);
  return !text.empty() && end && *end == '\0' && value >= low && value <= high;
}

struct Options
{
  std::string Scene, Json, Png;
  long long Samples = 0, Threads = 0, Repeats = 5;
  double Termination = std::numeric_limits<double>::infinity(); // none
};

/// Empty on success, else the message to fail with.
std::string ParseOptions(int argc, char* argv[], Options& options)
{
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    const std::string next = a + 1 < argc ? argv[a + 1] : "";
    const bool hasValue = a + 1 < argc;
    if (arg == "--samples" || arg == "--threads" || arg == "--repeats")
    {
      long long& target = arg == "--samples" ? options.Samples
        : arg == "--threads"                 ? options.Threads
                                             : options.Repeats;
      const long long high = arg == "--samples" ? 1000000000000LL : 1024;
      if (!hasValue || !ParseInteger(next, 1, high, target))
      {
        return arg + " needs a whole number from 1 to " + std::to_string(high);
      }
      ++a;
    }
    else if (arg == "--early-termination")
    {
      char* end = nullptr;
      options.Termination = std::strtod(next.c_str(), &end);
      if (!hasValue || !end || *end != '\0' || !(options.Termination > 0.0) ||
        options.Termination > 1.0)
      {
        return "--early-termination needs a number in (0, 1]";
      }
      ++a;
    }
    else if (arg == "--json" || arg == "--png")
    {
      if (!hasValue)
      {
        return arg + " needs a file name";
      }
      (arg == "--json" ? options.Json : options.Png) = next;
      ++a;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      return "unknown option '" + arg + "'\n" + Usage;
    }
    else if (options.Scene.empty())
    {
      options.Scene = arg;
    }
    else
    {
      return "more than one scene file given ('" + options.Scene + "', '" + arg + "')";
    }
  }
  if (options.Scene.empty() || options.Samples == 0)
  {
    return std::string("a scene file and --samples are needed\n") + Usage;
  }
  return std::string();
}

vtkNew<vtkFloatArray> MakeImage(const int size[2])
{
  vtkNew<vtkFloatArray> image;
  image->SetNumberOfComponents(4);
  image->SetNumberOfTuples(static_cast<vtkIdType>(size[0]) * size[1]);
  return image;
}
} // namespace

int main(int argc, char* argv[])
{
  // VTK's own messages are collected, not printed: failures get one message below.
  vtkNew<vtkStringOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);
  for (int a = 1; a < argc; ++a)
  {
    if (std::string(argv[a]) == "--help" || std::string(argv[a]) == "-h")
    {
      std::cout << Usage;
      return 0;
    }
  }
  Options options;
  const std::string optionError = ParseOptions(argc, argv, options);
  if (!optionError.empty())
  {
    return Fail(optionError);
  }
  const std::string backend = vtkCurvilinearSystem::UseThreadedBackend();
  vtkSMPTools::Initialize(static_cast<int>(options.Threads));
  const int threads = vtkSMPTools::GetEstimatedNumberOfThreads();

  vtkNew<vtkCurvilinearScene> scene;
  if (!scene->ReadFile(options.Scene) || !scene->LoadGrid())
  {
    return Fail(scene->GetErrorMessage());
  }
  Volume volume;
  const std::string volumeError = LoadVolume(scene, volume);
  if (!volumeError.empty())
  {
    return Fail(volumeError);
  }
  const int* size = scene->GetImageSize();
  const RayMaker maker(scene->GetCamera(), size, volume);
  std::vector<Ray> rays;
  const double meanStep = MakeRays(maker, options.Samples, rays);
  const long long hits =
    std::count_if(rays.begin(), rays.end(), [](const Ray& ray) { return ray.Length > 0.0; });
  if (hits == 0)
  {
    return Fail("no ray of the scene's camera meets the grid's bounding box");
  }
  const ExactTransfer exact(scene->GetVolumeProperty());
  const TableTransfer table(exact, volume.Range, meanStep);

  // Alternating, so that a change in the machine's load touches both variants alike.
  vtkNew<vtkFloatArray> exactImage = MakeImage(size), tableImage = MakeImage(size);
  Timing exactTiming, tableTiming;
  for (long long r = 0; r < options.Repeats; ++r)
  {
    Frame<double>(
      maker, volume, exact, options.Samples, options.Termination, rays, exactImage, exactTiming);
    Frame<float>(
      maker, volume, table, options.Samples, options.Termination, rays, tableImage, tableTiming);
  }

  if (!options.Png.empty())
  {
    vtkNew<vtkCurvilinearImageWriter> writer;
    writer->SetImage(exactImage, size[0], size[1]);
    writer->SetBackground(const_cast<double*>(scene->GetBackground()));
    if (!writer->WritePNG(options.Png))
    {
      return Fail(writer->GetErrorMessage());
    }
  }
  if (!options.Json.empty())
  {
    std::ofstream out(options.Json);
    out << "{\n"
        << "  \"image_size\": [" << size[0] << ", " << size[1] << "],\n"
        << "  \"grid_dimensions\": [" << volume.Dims[0] << ", " << volume.Dims[1] << ", "
        << volume.Dims[2] << "],\n"
        << "  \"rays\": " << rays.size() << ", \"rays_in_box\": " << hits << ",\n"
        << "  \"samples_requested\": " << options.Samples << ", \"mean_step\": " << meanStep
        << ",\n"
        << "  \"early_termination\": "
        << (std::isfinite(options.Termination) ? std::to_string(options.Termination) : "null")
        << ",\n"
        << "  \"repeats\": " << options.Repeats << ", \"threads\": " << threads
        << ", \"smp_backend\": \"" << backend << "\",\n"
        << "  \"double_exact\": " << VariantJson(exactTiming, threads, exactImage) << ",\n"
        << "  \"float_table\": " << VariantJson(tableTiming, threads, tableImage) << ",\n"
        << "  \"largest_difference\": " << LargestDifference(exactImage, tableImage) << "\n"
        << "}\n";
    if (!out)
    {
      return Fail("cannot write '" + options.Json + "'");
    }
  }
  std::cout << "cvfloor: " << size[0] << " x " << size[1] << ", " << hits << " rays in the box, "
            << volume.Dims[0] << " x " << volume.Dims[1] << " x " << volume.Dims[2] << " floats, "
            << threads << " threads (" << backend << "), best of " << options.Repeats << "\n";
  const std::pair<const char*, const Timing*> rows[] = { { "double exact ", &exactTiming },
    { "float + table", &tableTiming } };
  for (const auto& row : rows)
  {
    std::cout << "  " << row.first << ": frame " << 1000.0 * row.second->Best << " ms, "
              << row.second->Samples << " samples, " << NanosecondsPerSample(*row.second, threads)
              << " ns per sample per thread\n";
  }
  return 0;
}
