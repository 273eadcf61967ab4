// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The Catalyst adaptor (see the header): wraps the simulation's arrays, runs the scripts.
// No rendering and no copies of the simulation's data here.
#include "vtkCurvilinearInSituAdaptor.h"

#include "vtkCPDataDescription.h"
#include "vtkCPInputDataDescription.h"
#include "vtkCPProcessor.h"
#include "vtkCPPythonPipeline.h"
#include "vtkCellData.h"
#include "vtkCurvilinearSteeringFile.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkMPI.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPluginManager.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLStructuredGridWriter.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <thread>

#include <unistd.h> // mkdtemp, rmdir

vtkStandardNewMacro(vtkCurvilinearInSituAdaptor);

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The channel the scripts' TrivialProducer(registrationName="input") receives.
constexpr const char* ChannelName = "input";

/// How often a held (paused) run looks at the steering channel.
constexpr std::chrono::milliseconds PollInterval(50);

/// setenv unless the user already set the variable.
void DefaultEnvironment(const char* name, const char* value)
{
  setenv(name, value, 0);
}
}

//------------------------------------------------------------------------------
vtkCurvilinearInSituAdaptor::vtkCurvilinearInSituAdaptor()
  : Steering(vtkSmartPointer<vtkCurvilinearSteeringFile>::New())
{
  const char* plugin = std::getenv("CURVILINEAR_PLUGIN");
#ifdef CURVILINEAR_INSITU_DEFAULT_PLUGIN
  this->PluginFileName = plugin ? plugin : CURVILINEAR_INSITU_DEFAULT_PLUGIN;
#else
  this->PluginFileName = plugin ? plugin : "";
#endif
}

//------------------------------------------------------------------------------
vtkCurvilinearInSituAdaptor::~vtkCurvilinearInSituAdaptor()
{
  if (this->Processor)
  {
    this->Finalize();
  }
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::Fail(const std::string& message)
{
  this->LastError = message;
  return false;
}

//------------------------------------------------------------------------------
void vtkCurvilinearInSituAdaptor::SetSteeringFileName(const char* name)
{
  this->Steering->SetFileName(name ? name : "");
}

//------------------------------------------------------------------------------
const char* vtkCurvilinearInSituAdaptor::GetSteeringFileName() const
{
  return this->Steering->GetFileName();
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::Initialize(
  const std::vector<std::string>& scripts, vtkMPICommunicatorOpaqueComm* comm)
{
  this->LastError.clear();
  if (this->Processor)
  {
    return this->Fail("Initialize: already initialized (call Finalize first)");
  }
  if (scripts.empty())
  {
    return this->Fail("Initialize: no Catalyst script given");
  }
  for (const std::string& script : scripts)
  {
    if (!std::ifstream(script).good())
    {
      return this->Fail("Initialize: cannot read the Catalyst script '" + script + "'");
    }
  }
  auto processor = vtkSmartPointer<vtkCPProcessor>::New();
  if (!(comm ? processor->Initialize(*comm) : processor->Initialize()))
  {
    return this->Fail("Initialize: Catalyst (vtkCPProcessor) did not initialize");
  }
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  this->Rank = controller ? controller->GetLocalProcessId() : 0;
  this->NumberOfRanks = controller ? controller->GetNumberOfProcesses() : 1;
  this->Steering->SetController(controller);
  this->Processor = processor;
  std::vector<std::string> pipelines = scripts;
  if (!this->LoadPlugin() || (!this->WebAddress.empty() && !this->StartWeb(pipelines)))
  {
    const std::string message = this->LastError;
    this->Finalize();
    return this->Fail(message);
  }
  for (const std::string& script : pipelines)
  {
    // Version 1 (coprocessing) or 2 (extractors) as the script says ("# script-version: N"
    // or "paraview version X.Y" in its first comment lines); version 2 when it says nothing.
    vtkSmartPointer<vtkCPPythonPipeline> pipeline =
      vtkCPPythonPipeline::CreateAndInitializePipeline(script.c_str(), 2);
    if (!pipeline)
    {
      this->Finalize();
      return this->Fail("Initialize: the Catalyst script '" + script +
        "' did not load (its Python error is printed above)");
    }
    processor->AddPipeline(pipeline);
  }
  this->Description = vtkSmartPointer<vtkCPDataDescription>::New();
  this->Description->AddInput(ChannelName);
  // The steering entries are there for the simulation before its first step.
  this->UpdateSteering();
  this->NumberOfSteps = this->NumberOfCoProcessedSteps = 0;
  this->InSituSeconds = this->LastStepSeconds = 0.0;
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::StartWeb(std::vector<std::string>& scripts)
{
#ifdef CURVILINEAR_INSITU_WEB_SCRIPT
  // The script and its server find each other through the environment: inside legacy
  // Catalyst a script does not know its own path.
  DefaultEnvironment("CV_INSITU_WEB_SERVER", CURVILINEAR_INSITU_WEB_SERVER);
  DefaultEnvironment("CV_INSITU_WEB_PYTHON", CURVILINEAR_INSITU_WEB_PYTHON);
  setenv("CV_INSITU_WEB", this->WebAddress.c_str(), 1);
  if (this->Rank == 0)
  {
    // The page's controls land in a folder only this user can reach.
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/cvweb-XXXXXX";
    if (!mkdtemp(&pattern[0]))
    {
      return this->Fail("Initialize: cannot create the web view's folder " + pattern);
    }
    this->WebFolder = pattern;
    const std::string controls = this->WebFolder + "/controls.txt";
    setenv("CV_INSITU_WEB_CONTROLS", controls.c_str(), 1);
    this->Steering->SetOverlayFileName(controls.c_str());
  }
  scripts.emplace_back(CURVILINEAR_INSITU_WEB_SCRIPT);
  return true;
#else
  (void)scripts;
  return this->Fail("Initialize: this build has no web view");
#endif
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::WebFrameDue(long long step) const
{
  if (this->WebAddress.empty())
  {
    return false;
  }
  const long long every = static_cast<long long>(this->Steering->GetValue("web_every", 10.0));
  return every > 0 && step % every == 0;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::LoadPlugin()
{
  if (this->PluginFileName.empty())
  {
    return true;
  }
  vtkSMProxyManager* manager = vtkSMProxyManager::GetProxyManager();
  vtkSMSessionProxyManager* session = manager ? manager->GetActiveSessionProxyManager() : nullptr;
  if (!session)
  {
    return this->Fail("Initialize: Catalyst has no active session to load the plugin into");
  }
  // Already there (PV_PLUGIN_PATH, or loaded by another adaptor): loading twice fails.
  if (session->HasDefinition("representations", "CurvilinearVolumeRepresentation"))
  {
    return true;
  }
  if (!std::ifstream(this->PluginFileName).good())
  {
    return this->Fail("Initialize: the Curvilinear Volume plugin '" + this->PluginFileName +
      "' does not exist (set CURVILINEAR_PLUGIN)");
  }
  if (!manager->GetPluginManager()->LoadLocalPlugin(this->PluginFileName.c_str()))
  {
    return this->Fail("Initialize: cannot load the plugin '" + this->PluginFileName + "'");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::CheckGrid(const char* caller, const int globalDimensions[3],
  const int offset[3], const int dimensions[3], const int ghostLayers[6])
{
  this->LastError.clear();
  const std::string name(caller);
  if (!this->Processor)
  {
    return this->Fail(name + ": called before Initialize (or after Finalize)");
  }
  if (!globalDimensions || !offset || !dimensions || !ghostLayers)
  {
    return this->Fail(name + ": null pointer for the dimensions, offset or ghost layers");
  }
  static const char* const axes = "ijk";
  for (int a = 0; a < 3; ++a)
  {
    const std::string axis(1, axes[a]);
    if (globalDimensions[a] < 2)
    {
      return this->Fail(name + ": the global grid needs at least 2 points along " + axis +
        ", got " + std::to_string(globalDimensions[a]));
    }
    if (dimensions[a] < 2)
    {
      return this->Fail(name + ": this block needs at least 2 points along " + axis + ", got " +
        std::to_string(dimensions[a]));
    }
    if (offset[a] < 0 || offset[a] + dimensions[a] > globalDimensions[a])
    {
      return this->Fail(name + ": the block's points " + std::to_string(offset[a]) + ".." +
        std::to_string(offset[a] + dimensions[a] - 1) + " along " + axis +
        " are outside the global grid 0.." + std::to_string(globalDimensions[a] - 1));
    }
    const int lower = ghostLayers[2 * a], upper = ghostLayers[2 * a + 1];
    if (lower < 0 || upper < 0 || lower + upper >= dimensions[a])
    {
      return this->Fail(name + ": ghost layers " + std::to_string(lower) + " and " +
        std::to_string(upper) + " along " + axis + " leave no point of the block's " +
        std::to_string(dimensions[a]) + " to own");
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::SetGrid(const int globalDimensions[3], const int offset[3],
  const int dimensions[3], const int ghostLayers[6], const double* x, const double* y,
  const double* z)
{
  if (!this->CheckGrid("SetGrid", globalDimensions, offset, dimensions, ghostLayers))
  {
    return false;
  }
  if (!x || !y || !z)
  {
    return this->Fail(std::string("SetGrid: null pointer for the ") +
      (!x      ? "x"
          : !y ? "y"
               : "z") +
      " coordinates");
  }
  const vtkIdType points = static_cast<vtkIdType>(dimensions[0]) * dimensions[1] * dimensions[2];
  vtkNew<vtkSOADataArrayTemplate<double>> coordinates;
  coordinates->SetNumberOfComponents(3);
  const double* xyz[3] = { x, y, z };
  for (int a = 0; a < 3; ++a)
  {
    // save = true: the simulation keeps ownership; VTK never frees these.
    coordinates->SetArray(a, const_cast<double*>(xyz[a]), points, a == 2, true);
  }
  this->SetBlock(offset, dimensions, ghostLayers, coordinates);
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::SetInterleavedGrid(const int globalDimensions[3],
  const int offset[3], const int dimensions[3], const int ghostLayers[6], const double* xyz)
{
  if (!this->CheckGrid("SetInterleavedGrid", globalDimensions, offset, dimensions, ghostLayers))
  {
    return false;
  }
  if (!xyz)
  {
    return this->Fail("SetInterleavedGrid: null pointer for the coordinates");
  }
  const vtkIdType points = static_cast<vtkIdType>(dimensions[0]) * dimensions[1] * dimensions[2];
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  // save = 1: the simulation keeps ownership; VTK never frees it.
  coordinates->SetArray(const_cast<double*>(xyz), 3 * points, 1);
  this->SetBlock(offset, dimensions, ghostLayers, coordinates);
  return true;
}

//------------------------------------------------------------------------------
void vtkCurvilinearInSituAdaptor::SetBlock(
  const int offset[3], const int dimensions[3], const int ghostLayers[6], vtkDataArray* coordinates)
{
  const vtkIdType points = coordinates->GetNumberOfTuples();
  vtkNew<vtkPoints> grid;
  grid->SetData(coordinates);

  auto block = vtkSmartPointer<vtkStructuredGrid>::New();
  block->SetExtent(offset[0], offset[0] + dimensions[0] - 1, offset[1],
    offset[1] + dimensions[1] - 1, offset[2], offset[2] + dimensions[2] - 1);
  block->SetPoints(grid);

  const bool ghosts = ghostLayers[0] || ghostLayers[1] || ghostLayers[2] || ghostLayers[3] ||
    ghostLayers[4] || ghostLayers[5];
  if (ghosts)
  {
    // A point is a ghost when it lies in a ghost layer along any axis; a cell belongs to
    // the owner of its lowest corner.
    auto isGhost = [&](int a, int index)
    { return index < ghostLayers[2 * a] || index >= dimensions[a] - ghostLayers[2 * a + 1]; };
    vtkNew<vtkUnsignedCharArray> pointGhosts;
    pointGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
    pointGhosts->SetNumberOfValues(points);
    vtkNew<vtkUnsignedCharArray> cellGhosts;
    cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
    cellGhosts->SetNumberOfValues(
      static_cast<vtkIdType>(dimensions[0] - 1) * (dimensions[1] - 1) * (dimensions[2] - 1));
    vtkIdType pointId = 0, cellId = 0;
    for (int k = 0; k < dimensions[2]; ++k)
    {
      for (int j = 0; j < dimensions[1]; ++j)
      {
        for (int i = 0; i < dimensions[0]; ++i, ++pointId)
        {
          const bool ghost = isGhost(0, i) || isGhost(1, j) || isGhost(2, k);
          pointGhosts->SetValue(pointId, ghost ? vtkDataSetAttributes::DUPLICATEPOINT : 0);
          if (i + 1 < dimensions[0] && j + 1 < dimensions[1] && k + 1 < dimensions[2])
          {
            cellGhosts->SetValue(cellId++, ghost ? vtkDataSetAttributes::DUPLICATECELL : 0);
          }
        }
      }
    }
    block->GetPointData()->AddArray(pointGhosts);
    block->GetCellData()->AddArray(cellGhosts);
  }

  this->Blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  this->Blocks->SetNumberOfBlocks(static_cast<unsigned int>(this->NumberOfRanks));
  this->Blocks->SetBlock(static_cast<unsigned int>(this->Rank), block);
  this->Block = block;
  this->Cells = block->GetNumberOfCells();
  this->Wrapped.assign(1, coordinates);
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::SetField(
  const char* name, int association, const double* values, long long count)
{
  this->LastError.clear();
  if (!this->Processor)
  {
    return this->Fail("SetField: called before Initialize (or after Finalize)");
  }
  if (!this->Block)
  {
    return this->Fail("SetField: called before SetGrid (the field's size comes from the grid)");
  }
  if (!name || !*name)
  {
    return this->Fail("SetField: the field has no name");
  }
  if (!values)
  {
    return this->Fail(std::string("SetField: null pointer for the values of '") + name + "'");
  }
  if (association != POINTS && association != CELLS)
  {
    return this->Fail(std::string("SetField: '") + name + "': association " +
      std::to_string(association) + " is neither points (0) nor cells (1)");
  }
  const long long expected =
    association == POINTS ? static_cast<long long>(this->Block->GetNumberOfPoints()) : this->Cells;
  if (count != expected)
  {
    return this->Fail(std::string("SetField: '") + name + "' has " + std::to_string(count) +
      " values but the block has " + std::to_string(expected) +
      (association == POINTS ? " points" : " cells"));
  }
  if (std::string(name) == vtkDataSetAttributes::GhostArrayName())
  {
    return this->Fail(std::string("SetField: '") + name + "' is reserved for ghost marking");
  }
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetArray(const_cast<double*>(values), static_cast<vtkIdType>(count), 1);
  vtkDataSetAttributes* attributes = association == POINTS
    ? static_cast<vtkDataSetAttributes*>(this->Block->GetPointData())
    : static_cast<vtkDataSetAttributes*>(this->Block->GetCellData());
  attributes->AddArray(array);
  this->Wrapped.push_back(array.Get());
  return true;
}

//------------------------------------------------------------------------------
void vtkCurvilinearInSituAdaptor::MarkModified()
{
  // The simulation writes into the wrapped memory behind VTK's back.
  for (auto& array : this->Wrapped)
  {
    array->Modified();
  }
  this->Block->GetPoints()->Modified();
  this->Block->Modified();
  this->Blocks->Modified();
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::Execute(long long step, double time)
{
  this->LastError.clear();
  if (!this->Processor)
  {
    return this->Fail("Execute: called before Initialize (or after Finalize)");
  }
  if (!this->Block)
  {
    return this->Fail("Execute: called before SetGrid");
  }
  const double start = Now();
  if (this->UpdateSteering())
  {
    this->LogChanges(step - 1);
    this->PauseExpired = false;
  }

  bool ok = this->RunPipelines(step, time, this->WebFrameDue(step), false);
  ++this->NumberOfSteps;
  this->PauseIfAsked(step);
  ok = this->HoldWhilePaused(step, time) && ok;
  this->LastStepSeconds = Now() - start;
  this->InSituSeconds += this->LastStepSeconds;
  return ok ? true
            : this->Fail("Execute: Catalyst failed at step " + std::to_string(step) +
                " (its messages are printed above)");
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::RunPipelines(long long step, double time, bool force, bool held)
{
  this->Description->SetTimeData(time, static_cast<vtkIdType>(step));
  this->Description->SetForceOutput(force);
  vtkNew<vtkFieldData> steering;
  this->Steering->AddTo(steering);
  if (held)
  {
    // Tells the web view that the run holds at this step.
    vtkNew<vtkDoubleArray> array;
    array->SetName("web_held");
    array->InsertNextValue(1.0);
    steering->AddArray(array);
  }
  this->Description->SetUserData(steering);
  // The grid goes in before the scripts are asked: a version 2 script is imported on the
  // first request and builds its pipeline on the data it finds then. (Wrapping costs
  // nothing, so there is no reason to wait for the answer as copying adaptors do.)
  this->Description->GetInputDescriptionByName(ChannelName)->SetGrid(this->Blocks);
  if (!this->Processor->RequestDataDescription(this->Description))
  {
    return true;
  }
  this->MarkModified();
  ++this->NumberOfCoProcessedSteps;
  return this->Processor->CoProcess(this->Description) != 0;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::HoldWhilePaused(long long step, double time)
{
  const bool paused = this->Steering->GetValue("paused", 0.0) != 0.0;
  if (this->WebAddress.empty() || this->PauseExpired ||
    (!paused &&
      static_cast<long long>(this->Steering->GetValue("web_pause_at_step", -1.0)) != step))
  {
    return true;
  }
  const double timeout = this->Steering->GetValue("pause_timeout", 300.0);
  const double resumes = this->Steering->GetValue("resumes", 0.0);
  vtkMultiProcessController* controller = this->Steering->GetController();
  if (this->Rank == 0)
  {
    std::cout << "web: paused after step " << step << std::endl;
  }
  // The page shows the step the run holds at, as held.
  bool ok = this->RunPipelines(step, time, true, true);
  const double start = Now();
  for (;;)
  {
    // Process 0 decides when to stop waiting, so all processes leave together.
    int stop = this->Rank == 0 && Now() - start > timeout ? 1 : 0;
    if (controller && this->NumberOfRanks > 1)
    {
      controller->Broadcast(&stop, 1, 0);
    }
    if (stop)
    {
      // Nobody resumed: the run goes on, unheld until the steering changes.
      this->PauseExpired = true;
      if (this->Rank == 0)
      {
        std::cout << "web: nobody resumed within " << timeout << " s" << std::endl;
      }
      break;
    }
    if (this->UpdateSteering())
    {
      this->LogChanges(step);
      // The page resumes (or steps) by counting "resumes"; a steering file by paused = 0.
      if (this->Steering->GetValue("resumes", 0.0) != resumes ||
        (paused && this->Steering->GetValue("paused", 0.0) == 0.0))
      {
        break;
      }
      // A camera or transfer function change while paused: show it on this step.
      ok = this->RunPipelines(step, time, true, true) && ok;
    }
    std::this_thread::sleep_for(PollInterval);
  }
  if (this->Rank == 0)
  {
    std::cout << "web: resumed after step " << step << std::endl;
  }
  return ok;
}

//------------------------------------------------------------------------------
void vtkCurvilinearInSituAdaptor::LogChanges(long long step) const
{
  if (this->Rank != 0 || this->WebAddress.empty())
  {
    return;
  }
  for (const std::string& name : this->Steering->GetChangedNames())
  {
    std::vector<double> values;
    std::cout << "steering: after step " << step << " " << name;
    if (this->Steering->GetValues(name, values))
    {
      std::cout << " =";
      for (double value : values)
      {
        std::cout << " " << value;
      }
    }
    else
    {
      std::cout << " removed";
    }
    std::cout << "\n";
  }
  std::cout.flush();
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::UpdateSteering()
{
  if (!this->Steering->Update())
  {
    return false;
  }
  if (this->Rank == 0 && !this->Steering->GetLastProblem().empty())
  {
    std::cerr << "steering: lines skipped:\n" << this->Steering->GetLastProblem();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkCurvilinearInSituAdaptor::PauseIfAsked(long long step)
{
  std::vector<double> at;
  if (!this->Steering->GetValues("pause_at_step", at) || static_cast<long long>(at[0]) != step ||
    this->PausedAtStep == step)
  {
    return;
  }
  this->PausedAtStep = step;
  const double timeout = this->Steering->GetValue("pause_timeout", 300.0);
  vtkMultiProcessController* controller = this->Steering->GetController();
  if (this->Rank == 0)
  {
    std::cout << "steering: paused after step " << step << ", waiting for "
              << this->Steering->GetFileName() << " to change" << std::endl;
  }
  const double start = Now();
  for (;;)
  {
    // Process 0 decides when to stop waiting, so all processes leave together.
    int stop = this->Rank == 0 && Now() - start > timeout ? 1 : 0;
    if (controller && this->NumberOfRanks > 1)
    {
      controller->Broadcast(&stop, 1, 0);
    }
    if (stop || this->Steering->Update())
    {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (this->Rank == 0)
  {
    std::cout << "steering: resumed after step " << step << std::endl;
  }
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::Finalize()
{
  this->LastError.clear();
  if (!this->Processor)
  {
    return this->Fail("Finalize: called before Initialize (or twice)");
  }
  const bool ok = this->Processor->Finalize() != 0;
  this->Processor = nullptr;
  this->Description = nullptr;
  this->Blocks = nullptr;
  this->Block = nullptr;
  this->Wrapped.clear();
  this->Steering->SetController(nullptr);
  if (!this->WebFolder.empty())
  {
    // The web script stopped its server when Catalyst finalized it: nothing writes here.
    std::remove((this->WebFolder + "/controls.txt").c_str());
    rmdir(this->WebFolder.c_str());
    this->WebFolder.clear();
  }
  return ok ? true : this->Fail("Finalize: Catalyst failed to finalize");
}

//------------------------------------------------------------------------------
bool vtkCurvilinearInSituAdaptor::WriteBlock(const char* fileName)
{
  this->LastError.clear();
  if (!this->Block)
  {
    return this->Fail("WriteBlock: no grid (call SetGrid first)");
  }
  if (!fileName || !*fileName)
  {
    return this->Fail("WriteBlock: no file name");
  }
  this->MarkModified();
  vtkNew<vtkXMLStructuredGridWriter> writer;
  writer->SetInputData(this->Block);
  writer->SetFileName(fileName);
  return writer->Write() ? true
                         : this->Fail(std::string("WriteBlock: cannot write '") + fileName + "'");
}

//------------------------------------------------------------------------------
void vtkCurvilinearInSituAdaptor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PluginFileName: " << this->PluginFileName << "\n";
  os << indent << "WebAddress: " << this->WebAddress << "\n";
  os << indent << "WebFolder: " << this->WebFolder << "\n";
  os << indent << "Processor: " << this->Processor.Get() << "\n";
  os << indent << "Description: " << this->Description.Get() << "\n";
  os << indent << "Blocks: " << this->Blocks.Get() << "\n";
  os << indent << "Block: " << this->Block.Get() << "\n";
  os << indent << "Steering:\n";
  this->Steering->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Wrapped arrays: " << this->Wrapped.size() << "\n";
  os << indent << "Rank: " << this->Rank << " of " << this->NumberOfRanks << "\n";
  os << indent << "Cells: " << this->Cells << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "NumberOfCoProcessedSteps: " << this->NumberOfCoProcessedSteps << "\n";
  os << indent << "PausedAtStep: " << this->PausedAtStep << "\n";
  os << indent << "PauseExpired: " << this->PauseExpired << "\n";
  os << indent << "InSituSeconds: " << this->InSituSeconds << "\n";
  os << indent << "LastStepSeconds: " << this->LastStepSeconds << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
