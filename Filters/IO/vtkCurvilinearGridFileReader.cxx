// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Reads and checks curvilinear grid files (see the header).
#include "vtkCurvilinearGridFileReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCurvilinearLegacyCheck.h"
#include "vtkCurvilinearPlot3DCheck.h"
#include "vtkCurvilinearXMLStructuredGridReader.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkStructuredGridReader.h"

#include <cctype>
#include <fstream>

vtkStandardNewMacro(vtkCurvilinearGridFileReader);

namespace
{
/// Collects the errors a VTK reader reports instead of letting them print.
class ErrorCollector
{
public:
  explicit ErrorCollector(vtkObject* reader)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* self, void* text)
      {
        auto* collector = static_cast<ErrorCollector*>(self);
        if (text && collector->First.empty())
        {
          collector->First = static_cast<const char*>(text);
          // Keep the message itself, without VTK's "ERROR: In file, line N\nClass (0x...): "
          // preamble.
          std::string& first = collector->First;
          if (first.compare(0, 4, "ERRO") == 0 || first.compare(0, 4, "Warn") == 0)
          {
            const auto newline = first.find('\n');
            const auto object = first.find("): ", newline == std::string::npos ? 0 : newline);
            if (newline != std::string::npos && object != std::string::npos)
            {
              first.erase(0, object + 3);
            }
          }
          const auto end = first.find_last_not_of("\n ");
          first.erase(end == std::string::npos ? 0 : end + 1);
        }
        collector->Count++;
      });
    reader->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    reader->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  std::string Detail() const { return this->First.empty() ? std::string() : ": " + this->First; }
  int Count = 0;
  std::string First;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

bool Readable(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  return file.good();
}

std::string Extension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string extension = path.substr(dot);
  for (char& c : extension)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return extension;
}
} // namespace

//------------------------------------------------------------------------------
vtkCurvilinearGridFileReader::vtkCurvilinearGridFileReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkCurvilinearGridFileReader::~vtkCurvilinearGridFileReader() = default;

//------------------------------------------------------------------------------
void vtkCurvilinearGridFileReader::SetFileName(const std::string& fileName)
{
  this->FileName = fileName;
  this->Plot3DGeometry.clear();
  this->Plot3DSolution.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkCurvilinearGridFileReader::SetPlot3DFiles(
  const std::string& xyz, const std::string& q, int function)
{
  this->FileName.clear();
  this->Plot3DGeometry = xyz;
  this->Plot3DSolution = q;
  this->Plot3DFunction = function;
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkCurvilinearGridFileReader::Read()
{
  // An ErrorEvent observer keeps vtkErrorMacro from printing (the caller reports).
  vtkNew<vtkCallbackCommand> quiet;
  const unsigned long tag = this->AddObserver(vtkCommand::ErrorEvent, quiet);
  this->Update();
  this->RemoveObserver(tag);
  return this->ErrorMessage.empty();
}

//------------------------------------------------------------------------------
int vtkCurvilinearGridFileReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  if (!this->ReadGrid())
  {
    vtkErrorMacro(<< this->ErrorMessage);
    info->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    return 1;
  }
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Grid->GetExtent(), 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkCurvilinearGridFileReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkStructuredGrid* output = vtkStructuredGrid::GetData(outputVector, 0);
  if (this->Grid)
  {
    output->ShallowCopy(this->Grid);
  }
  else
  {
    output->Initialize();
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearGridFileReader::Fail(const std::string& message)
{
  this->ErrorMessage = message;
  this->Grid = nullptr;
  return false;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearGridFileReader::ReadGrid()
{
  this->ErrorMessage.clear();
  this->Grid = nullptr;
  bool read;
  if (!this->Plot3DGeometry.empty())
  {
    read = this->ReadPlot3D();
  }
  else if (this->FileName.empty())
  {
    return this->Fail("no grid file given");
  }
  else if (!Readable(this->FileName))
  {
    return this->Fail("cannot open grid file '" + this->FileName + "'");
  }
  else if (Extension(this->FileName) == ".vts")
  {
    read = this->ReadXML();
  }
  else if (Extension(this->FileName) == ".vtk")
  {
    read = this->ReadLegacy();
  }
  else
  {
    return this->Fail("grid file '" + this->FileName + "' has extension '" +
      Extension(this->FileName) + "'; expected .vts, .vtk or a PLOT3D pair");
  }
  if (!read)
  {
    return false;
  }
  // Readers can return a grid whose points do not match its dimensions (truncated data).
  const std::string name = this->FileName.empty() ? this->Plot3DGeometry : this->FileName;
  int dims[3];
  this->Grid->GetDimensions(dims);
  const long long expected = static_cast<long long>(dims[0]) * dims[1] * dims[2];
  const long long points = this->Grid->GetPoints() ? this->Grid->GetNumberOfPoints() : 0;
  if (expected <= 0 || points != expected)
  {
    return this->Fail("grid file '" + name + "' is inconsistent or truncated: dimensions " +
      std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
      " but " + std::to_string(points) + " points");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearGridFileReader::ReadXML()
{
  vtkNew<vtkCurvilinearXMLStructuredGridReader> reader;
  ErrorCollector errors(reader);
  if (!reader->CanReadFile(this->FileName.c_str()))
  {
    return this->Fail("'" + this->FileName + "' is not a VTK XML structured grid file");
  }
  reader->SetFileName(this->FileName.c_str());
  reader->Update();
  vtkStructuredGrid* grid = reader->GetOutput();
  if (errors.Count || reader->GetErrorCode() || !grid || grid->GetNumberOfPoints() == 0)
  {
    return this->Fail("cannot read grid file '" + this->FileName + "'" +
      (errors.Count ? errors.Detail() : std::string(": no points (empty or truncated file)")));
  }
  this->Grid = grid;
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearGridFileReader::ReadLegacy()
{
  vtkNew<vtkStructuredGridReader> reader;
  ErrorCollector errors(reader);
  reader->SetFileName(this->FileName.c_str());
  if (!reader->IsFileStructuredGrid())
  {
    return this->Fail("'" + this->FileName + "' is not a legacy VTK structured grid file");
  }
  const std::string checkError = vtkCurvilinearLegacyCheck::CheckFile(this->FileName);
  if (!checkError.empty())
  {
    return this->Fail(checkError);
  }
  reader->Update();
  vtkStructuredGrid* grid = reader->GetOutput();
  if (errors.Count || !grid || grid->GetNumberOfPoints() == 0)
  {
    return this->Fail("cannot read grid file '" + this->FileName + "'" +
      (errors.Count ? errors.Detail() : std::string(": no points (empty or truncated file)")));
  }
  this->Grid = grid;
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearGridFileReader::ReadPlot3D()
{
  for (const std::string* file : { &this->Plot3DGeometry, &this->Plot3DSolution })
  {
    if (!file->empty() && !Readable(*file))
    {
      return this->Fail("cannot open PLOT3D file '" + *file + "'");
    }
  }
  const std::string sizeError =
    vtkCurvilinearPlot3DCheck::CheckFiles(this->Plot3DGeometry, this->Plot3DSolution);
  if (!sizeError.empty())
  {
    return this->Fail(sizeError);
  }
  vtkNew<vtkMultiBlockPLOT3DReader> reader;
  ErrorCollector errors(reader);
  reader->SetXYZFileName(this->Plot3DGeometry.c_str());
  if (!this->Plot3DSolution.empty())
  {
    reader->SetQFileName(this->Plot3DSolution.c_str());
  }
  reader->AutoDetectFormatOn();
  reader->SetScalarFunctionNumber(this->Plot3DFunction);
  reader->Update();
  vtkMultiBlockDataSet* blocks = reader->GetOutput();
  vtkStructuredGrid* grid = blocks && blocks->GetNumberOfBlocks() > 0
    ? vtkStructuredGrid::SafeDownCast(blocks->GetBlock(0))
    : nullptr;
  if (errors.Count || !grid || grid->GetNumberOfPoints() == 0)
  {
    return this->Fail("cannot read PLOT3D files '" + this->Plot3DGeometry + "' and '" +
      this->Plot3DSolution + "'" +
      (errors.Count ? errors.Detail() : std::string(": no grid (truncated or not PLOT3D)")));
  }
  this->Grid = grid;
  return true;
}

//------------------------------------------------------------------------------
void vtkCurvilinearGridFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Plot3DGeometry: " << this->Plot3DGeometry << "\n";
  os << indent << "Plot3DSolution: " << this->Plot3DSolution << "\n";
  os << indent << "Plot3DFunction: " << this->Plot3DFunction << "\n";
  os << indent << "ErrorMessage: " << (this->ErrorMessage.empty() ? "(none)" : this->ErrorMessage)
     << "\n";
}
