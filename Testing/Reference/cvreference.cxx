// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// cvreference: the brute-force reference renderer the fast renderer (cvrender) is checked
// against. Renders a scene file (scene-format.md) by sampling every ray at the midpoints
// of equal segments across the grid's bounding box, locating each sample exhaustively,
// in double precision and without early ray termination.
//
//   cvreference SCENE.json --raw OUT.npy [--png OUT.png] [--step H] [--threads N]
//               [--blend composite|maximum|minimum]
//
// Slow on purpose and independent on purpose: it uses the project's scene and image IO,
// never Filters/RayCast (see README.md). Any problem is one message on stderr, exit 1.
#include "ReferenceField.h"
#include "ReferenceRays.h"

#include "vtkColorTransferFunction.h"
#include "vtkCurvilinearImageWriter.h"
#include "vtkCurvilinearScene.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSMPTools.h"
#include "vtkStringOutputWindow.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* Usage = "usage: cvreference SCENE.json --raw OUT.npy [--png OUT.png] [--step H]\n"
                    "         [--threads N] [--blend composite|maximum|minimum]\n";

enum class Blend
{
  Composite,
  Maximum,
  Minimum
};

struct Options
{
  std::string Scene, Raw, Png;
  double Step = 0.0; // 0: the default step
  int Threads = 0;   // 0: vtkSMPTools' default
  Blend Mode = Blend::Composite;
};

int Fail(const std::string& message)
{
  std::cerr << "cvreference: error: " << message << "\n";
  return 1;
}

bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value);
}

/// Fills the options from the command line; false with a message on any problem.
bool ParseOptions(int argc, char* argv[], Options& options, std::string& error)
{
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    const bool hasValue = a + 1 < argc;
    const std::string value = hasValue ? argv[a + 1] : "";
    double number = 0.0;
    if (arg == "--raw" || arg == "--png")
    {
      if (!hasValue)
      {
        error = arg + " needs a file name";
        return false;
      }
      (arg == "--raw" ? options.Raw : options.Png) = value;
      ++a;
    }
    else if (arg == "--step")
    {
      if (!hasValue || !ParseNumber(value, number) || !(number > 0.0))
      {
        error = "--step needs a positive number";
        return false;
      }
      options.Step = number;
      ++a;
    }
    else if (arg == "--threads")
    {
      if (!hasValue || !ParseNumber(value, number) || number < 1 || number > 1024 ||
        number != std::floor(number))
      {
        error = "--threads needs a whole number from 1 to 1024";
        return false;
      }
      options.Threads = static_cast<int>(number);
      ++a;
    }
    else if (arg == "--blend")
    {
      if (value == "composite" || value == "maximum" || value == "minimum")
      {
        options.Mode = value == "composite" ? Blend::Composite
          : value == "maximum"              ? Blend::Maximum
                                            : Blend::Minimum;
        ++a;
      }
      else
      {
        error = "--blend must be composite, maximum or minimum";
        return false;
      }
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      error = "unknown option '" + arg + "'\n" + Usage;
      return false;
    }
    else if (options.Scene.empty())
    {
      options.Scene = arg;
    }
    else
    {
      error = "more than one scene file given ('" + options.Scene + "', '" + arg + "')";
      return false;
    }
  }
  if (options.Scene.empty() || options.Raw.empty())
  {
    error = std::string(options.Scene.empty() ? "no scene file given" : "no --raw file given") +
      "\n" + Usage;
    return false;
  }
  return true;
}

/// Renders rows of the image; a vtkSMPTools functor, every row independent of the others.
class ReferenceRenderer
{
public:
  ReferenceRenderer(const ReferenceField& field, vtkCurvilinearScene* scene, const Options& options,
    double step, vtkFloatArray* image)
    : Field(field)
    , Rays(scene->GetCamera(), scene->GetImageSize()[0], scene->GetImageSize()[1])
    , Width(scene->GetImageSize()[0])
    , Height(scene->GetImageSize()[1])
    , Mode(options.Mode)
    , Step(step)
    , Image(image->GetPointer(0))
    , SamplesPerRow(scene->GetImageSize()[1], 0)
  {
    vtkVolumeProperty* property = scene->GetVolumeProperty();
    this->Color = property->GetRGBTransferFunction(0);
    this->Opacity = property->GetScalarOpacity(0);
    this->UnitDistance = property->GetScalarOpacityUnitDistance(0);
    this->Shade = property->GetShade(0) != 0;
    this->Ambient = property->GetAmbient(0);
    this->Diffuse = property->GetDiffuse(0);
    this->Specular = property->GetSpecular(0);
    this->SpecularPower = property->GetSpecularPower(0);
    // Headlight: light and viewer both along -d, so the half vector is -d too.
    for (int i = 0; i < 3; ++i)
    {
      this->Light[i] = -this->Rays.GetDirection()[i];
      this->Half[i] = 2.0 * this->Light[i];
    }
    ReferenceNormalize(this->Half);
    const double* range = field.GetScalarRange();
    this->GradientFloor = 1e-9 * (range[1] - range[0]) / field.GetLocator().GetDiagonal();
  }

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd)
  {
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      for (int column = 0; column < this->Width; ++column)
      {
        // The image's row 0 is the bottom one; the scene counts rows from the top.
        float* pixel = this->Image + 4 * (row * this->Width + column);
        const int rowFromTop = this->Height - 1 - static_cast<int>(row);
        this->RenderPixel(column, rowFromTop, pixel, this->SamplesPerRow[row]);
      }
    }
  }

  long long CountSamples() const
  {
    long long total = 0;
    for (long long count : this->SamplesPerRow)
    {
      total += count;
    }
    return total;
  }

private:
  /// Premultiplied colour and opacity gathered along one ray.
  struct Pixel
  {
    double Color[3] = { 0.0, 0.0, 0.0 };
    double Alpha = 0.0;
  };

  void RenderPixel(int column, int rowFromTop, float rgba[4], long long& samples) const
  {
    double origin[3], direction[3], tEnter, tLeave;
    this->Rays.Ray(column, rowFromTop, origin, direction);
    Pixel pixel;
    if (ReferenceClipToBox(origin, direction, this->Field.GetLocator().GetBounds(), tEnter, tLeave))
    {
      // N equal segments over the box, sampled at their midpoints.
      const double segments = std::ceil((tLeave - tEnter) / this->Step);
      const double length = (tLeave - tEnter) / segments;
      const bool withGradient = this->Shade && this->Mode == Blend::Composite;
      bool found = false;
      double extreme = 0.0;
      for (double n = 0.0; n < segments; n += 1.0)
      {
        const double t = tEnter + (n + 0.5) * length;
        const double p[3] = { origin[0] + t * direction[0], origin[1] + t * direction[1],
          origin[2] + t * direction[2] };
        const ReferenceSample sample = this->Field.Sample(p, withGradient);
        if (!sample.Valid)
        {
          continue;
        }
        ++samples;
        if (this->Mode == Blend::Composite)
        {
          this->Composite(sample, length, pixel);
        }
        else
        {
          const bool better =
            this->Mode == Blend::Maximum ? sample.Value > extreme : sample.Value < extreme;
          extreme = !found || better ? sample.Value : extreme;
          found = true;
        }
      }
      if (found)
      {
        pixel.Alpha = this->Opacity->GetValue(extreme);
        this->Color->GetColor(extreme, pixel.Color);
        for (double& channel : pixel.Color)
        {
          channel *= pixel.Alpha;
        }
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      rgba[i] = static_cast<float>(pixel.Color[i]);
    }
    rgba[3] = static_cast<float>(pixel.Alpha);
  }

  /// Front-to-back compositing of one sample standing for a segment of the given length.
  void Composite(const ReferenceSample& sample, double length, Pixel& pixel) const
  {
    const double a = this->Opacity->GetValue(sample.Value);
    if (!(a > 0.0))
    {
      return;
    }
    const double corrected = a >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - a, length / this->UnitDistance);
    double c[3];
    this->Color->GetColor(sample.Value, c);
    if (this->Shade)
    {
      this->ApplyShading(sample, c);
    }
    const double weight = (1.0 - pixel.Alpha) * corrected;
    for (int i = 0; i < 3; ++i)
    {
      pixel.Color[i] += weight * c[i];
    }
    pixel.Alpha += weight;
  }

  /// Phong with a headlight; ambient alone where the gradient vanishes.
  void ApplyShading(const ReferenceSample& sample, double c[3]) const
  {
    const double magnitude = std::sqrt(ReferenceDot(sample.Gradient, sample.Gradient));
    if (!sample.HasGradient || !(magnitude > this->GradientFloor))
    {
      for (int i = 0; i < 3; ++i)
      {
        c[i] *= this->Ambient;
      }
      return;
    }
    const double normal[3] = { sample.Gradient[0] / magnitude, sample.Gradient[1] / magnitude,
      sample.Gradient[2] / magnitude };
    const double diffuse = std::abs(ReferenceDot(normal, this->Light));
    const double halfway = std::abs(ReferenceDot(normal, this->Half));
    const double specular = std::pow(halfway, this->SpecularPower);
    for (int i = 0; i < 3; ++i)
    {
      const double lit =
        c[i] * (this->Ambient + this->Diffuse * diffuse) + this->Specular * specular;
      c[i] = std::min(1.0, std::max(0.0, lit));
    }
  }

  const ReferenceField& Field;
  const ReferenceRays Rays;
  const int Width, Height;
  const Blend Mode;
  const double Step;
  float* Image;
  std::vector<long long> SamplesPerRow;
  vtkColorTransferFunction* Color;
  vtkPiecewiseFunction* Opacity;
  double UnitDistance;
  bool Shade;
  double Ambient, Diffuse, Specular, SpecularPower;
  double Light[3], Half[3];
  double GradientFloor;
};
} // namespace

int main(int argc, char* argv[])
{
  // VTK's own messages are collected, not printed: a failure is one message below.
  vtkNew<vtkStringOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);

  Options options;
  std::string error;
  if (!ParseOptions(argc, argv, options, error))
  {
    return Fail(error);
  }
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  vtkSMPTools::Initialize(options.Threads);

  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkCurvilinearScene> scene;
  if (!scene->ReadFile(options.Scene) || !scene->LoadGrid())
  {
    return Fail(scene->GetErrorMessage());
  }
  ReferenceField field;
  if (!field.Initialize(
        scene->GetGrid(), scene->GetArrayName(), scene->GetArrayAssociation(), error))
  {
    return Fail(error);
  }
  const double diagonal = field.GetLocator().GetDiagonal();
  const double step = options.Step > 0.0 ? options.Step
    : scene->GetSampleDistance() > 0.0   ? 0.25 * scene->GetSampleDistance()
                                         : diagonal / 2000.0;
  if (!(step > 0.0))
  {
    return Fail("the grid has no extent, so there is no default step; give --step");
  }

  // A render can take minutes: find out first whether its outputs can be written.
  for (const std::string& path : { options.Raw, options.Png })
  {
    if (!path.empty() && !std::ofstream(path, std::ios::binary | std::ios::app))
    {
      return Fail("cannot write '" + path + "'");
    }
  }

  const int width = scene->GetImageSize()[0], height = scene->GetImageSize()[1];
  vtkNew<vtkFloatArray> image;
  image->SetNumberOfComponents(4);
  image->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  ReferenceRenderer renderer(field, scene, options, step, image);
  vtkSMPTools::For(0, height, renderer);

  vtkNew<vtkCurvilinearImageWriter> writer;
  writer->SetImage(image, width, height);
  writer->SetBackground(const_cast<double*>(scene->GetBackground()));
  if (!writer->WriteNPY(options.Raw) || (!options.Png.empty() && !writer->WritePNG(options.Png)))
  {
    return Fail(writer->GetErrorMessage());
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  std::cout << "cvreference: " << width << " x " << height << " in " << elapsed.count()
            << " s, step " << step << ", " << renderer.CountSamples() << " samples in cells, "
            << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads ("
            << vtkSMPTools::GetBackend() << ")\n";
  return 0;
}
