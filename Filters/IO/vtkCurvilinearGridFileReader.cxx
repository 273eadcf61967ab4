// Reads and checks curvilinear grid files (see the header).
#include "vtkCurvilinearGridFileReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCurvilinearXMLStructuredGridReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"
#include "vtkStructuredGridReader.h"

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
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* text) {
      auto* collector = static_cast<ErrorCollector*>(self);
      if (text && collector->First.empty())
      {
        collector->First = static_cast<const char*>(text);
        // Keep the message itself, without VTK's "ERROR: In file, line ..." preamble.
        const auto end = collector->First.find_last_not_of("\n ");
        collector->First.erase(end == std::string::npos ? 0 : end + 1);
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
vtkCurvilinearGridFileReader::vtkCurvilinearGridFileReader() = default;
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
vtkStructuredGrid* vtkCurvilinearGridFileReader::GetOutput()
{
  return this->Output;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearGridFileReader::Fail(const std::string& message)
{
  this->ErrorMessage = message;
  this->Output = nullptr;
  return false;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearGridFileReader::Read()
{
  this->ErrorMessage.clear();
  this->Output = nullptr;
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
  this->Output->GetDimensions(dims);
  const long long expected = static_cast<long long>(dims[0]) * dims[1] * dims[2];
  const long long points = this->Output->GetPoints() ? this->Output->GetNumberOfPoints() : 0;
  if (expected <= 0 || points != expected)
  {
    return this->Fail("grid file '" + name + "' is inconsistent or truncated: dimensions " +
      std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
      std::to_string(dims[2]) + " but " + std::to_string(points) + " points");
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
  this->Output = grid;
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
  reader->Update();
  vtkStructuredGrid* grid = reader->GetOutput();
  if (errors.Count || !grid || grid->GetNumberOfPoints() == 0)
  {
    return this->Fail("cannot read grid file '" + this->FileName + "'" +
      (errors.Count ? errors.Detail() : std::string(": no points (empty or truncated file)")));
  }
  this->Output = grid;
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
  this->Output = grid;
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
}
