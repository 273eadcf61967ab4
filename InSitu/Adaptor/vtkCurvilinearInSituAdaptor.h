// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearInSituAdaptor
 * @brief   Hands a simulation's curvilinear grid and fields to legacy Catalyst, uncopied.
 *
 * The C++ side of the in-situ API (CurvilinearInSitu.h is the C side simulation codes
 * call). It owns a vtkCPProcessor running the Catalyst Python scripts it was given
 * (version 2 scripts through vtkCPPythonScriptV2Pipeline, version 1 scripts through
 * vtkCPPythonScriptPipeline: the version is detected from each script), loads the
 * Curvilinear Volume plugin into Catalyst so scripts can use the "Curvilinear Volume"
 * representation, and describes the simulation's memory to it:
 *
 * - The grid is one vtkStructuredGrid per MPI process, its extent in the global index
 *   space, placed as block `rank` of a vtkMultiBlockDataSet with one block per process
 *   (what the Catalyst channel "input" holds). Its points are the simulation's x, y and
 *   z arrays themselves (a vtkSOADataArrayTemplate over the three pointers, SetGrid) or
 *   its interleaved xyz array (a vtkDoubleArray over it, SetInterleavedGrid), and every
 *   field is a vtkDoubleArray over the simulation's pointer: nothing is copied, so the
 *   arrays must stay valid, at the same address, until Finalize (or the next SetGrid).
 * - Ghost layers (points a neighbour owns, kept for the solver's stencil) are marked in
 *   vtkGhostType: their points as DUPLICATEPOINT, the cells whose lowest corner is such a
 *   point as DUPLICATECELL. The renderer skips DUPLICATECELL cells, so every cell of the
 *   global grid is drawn exactly once over all processes.
 * - Execute(step, time) asks the scripts whether they want this step; only when one does
 *   are the arrays marked modified (the simulation has written to them in place) and the
 *   pipelines run. Between steps it re-reads the steering file (vtkCurvilinearSteeringFile)
 *   and hands its entries to the scripts as field data of the data description.
 *
 * - With a web address (SetWebAddress, or CV_INSITU_WEB through the C API) the adaptor adds
 *   the web view's Catalyst script (InSitu/Web/web_view.py), whose process 0 starts the
 *   page's server, and reads the page's controls as the steering overlay file: a web frame
 *   every `web_every` steps (steering entry, default 10); `paused = 1` or
 *   `web_pause_at_step = N` hold the run after the step until the page resumes it, and
 *   any other change meanwhile renders the same step again, so the page shows it at once.
 *
 * Every method reports failure by returning false with a message in GetLastError(); none
 * throws or aborts, so a mistake in the in-situ setup cannot take the simulation down.
 *
 * Not here: no rendering code (the scripts and the plugin do that), no MPI calls of its
 * own beyond what Catalyst's controller does.
 *
 * @sa vtkCurvilinearSteeringFile vtkCPProcessor vtkCPPythonScriptV2Pipeline
 */
#ifndef vtkCurvilinearInSituAdaptor_h
#define vtkCurvilinearInSituAdaptor_h

#include "vtkCurvilinearVolumeInSituModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <string> // for names and messages
#include <vector> // for the scripts and fields

class vtkCPDataDescription;
class vtkCPProcessor;
class vtkCurvilinearSteeringFile;
class vtkDataArray;
class vtkMPICommunicatorOpaqueComm;
class vtkMultiBlockDataSet;
class vtkStructuredGrid;

class VTKCURVILINEARVOLUMEINSITU_EXPORT vtkCurvilinearInSituAdaptor : public vtkObject
{
public:
  static vtkCurvilinearInSituAdaptor* New();
  vtkTypeMacro(vtkCurvilinearInSituAdaptor, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Where a field lives.
  enum Association
  {
    POINTS = 0,
    CELLS = 1
  };

  ///@{
  /**
   * The Curvilinear Volume plugin loaded into Catalyst at Initialize. Default: the
   * environment variable CURVILINEAR_PLUGIN when set, else the plugin of the build this
   * library belongs to. Empty: load nothing (the scripts then cannot use the
   * representation unless PV_PLUGIN_PATH provides it).
   */
  vtkSetStdStringFromCharMacro(PluginFileName);
  vtkGetCharFromStdStringMacro(PluginFileName);
  ///@}

  ///@{
  /**
   * `[HOST:]PORT` of the web view (InSitu/Web/README.md), before Initialize; empty (the
   * default): none. Must be the same on every process.
   */
  vtkSetStdStringFromCharMacro(WebAddress);
  vtkGetCharFromStdStringMacro(WebAddress);
  ///@}

  ///@{
  /// The steering file re-read before every step (empty, the default: no steering).
  void SetSteeringFileName(const char* name);
  const char* GetSteeringFileName() const;
  ///@}

  /**
   * Starts Catalyst on the processes of `comm` (null: MPI_COMM_WORLD, or no MPI when
   * ParaView runs without it) and adds one pipeline per script. Fails when a script is
   * missing or does not import; then nothing is left running.
   */
  bool Initialize(const std::vector<std::string>& scripts, vtkMPICommunicatorOpaqueComm* comm);

  /**
   * Describes this process's block of the grid: the global point dimensions, the global
   * index of its first point, its point dimensions and how many point layers on each side
   * (lower i, upper i, lower j, upper j, lower k, upper k) are ghosts. x, y and z hold
   * the coordinates of the block's points, i fastest, and are used in place. Replaces any
   * previous grid and drops all fields.
   */
  bool SetGrid(const int globalDimensions[3], const int offset[3], const int dimensions[3],
    const int ghostLayers[6], const double* x, const double* y, const double* z);

  /**
   * The same with the coordinates interleaved, x y z of each point in turn (3 values per
   * point), as one array used in place. The faster layout to render: ParaView and the
   * ray caster read interleaved double coordinates directly, while separate x, y, z
   * arrays go through VTK's generic (per-value) array interface; see InSitu/README.md.
   */
  bool SetInterleavedGrid(const int globalDimensions[3], const int offset[3],
    const int dimensions[3], const int ghostLayers[6], const double* xyz);

  /**
   * Adds (or replaces) a named field of the block, used in place: one value per point or
   * per cell of the block (ghosts included), i fastest. `count` is the number of values the
   * caller has, checked against the block.
   */
  bool SetField(const char* name, int association, const double* values, long long count);

  /**
   * Runs the Catalyst pipelines for this step if any wants it (collective). Re-reads the
   * steering file first. Returns false when Catalyst fails; the simulation may go on.
   */
  bool Execute(long long step, double time);

  /// Ends Catalyst (collective). The simulation's arrays are released.
  bool Finalize();

  /// Writes this process's block (points, fields and ghost arrays) as a .vts file.
  bool WriteBlock(const char* fileName);

  /// The steering entries as of the last Execute.
  vtkCurvilinearSteeringFile* GetSteering() { return this->Steering; }

  /// Message of the last failure (empty after a success).
  const std::string& GetLastError() const { return this->LastError; }

  ///@{
  /// Statistics: calls to Execute, steps the pipelines ran, and the wall time spent in
  /// Execute (in situ: steering, Catalyst, rendering and writing the extracts).
  vtkGetMacro(NumberOfSteps, long long);
  vtkGetMacro(NumberOfCoProcessedSteps, long long);
  vtkGetMacro(InSituSeconds, double);
  vtkGetMacro(LastStepSeconds, double);
  ///@}

  ///@{
  /// This process's rank and the number of processes (after Initialize).
  vtkGetMacro(Rank, int);
  vtkGetMacro(NumberOfRanks, int);
  ///@}

  /// True between a successful Initialize and Finalize.
  bool IsInitialized() const { return this->Processor != nullptr; }
  /// True once SetGrid succeeded.
  bool HasGrid() const { return this->Block != nullptr; }

protected:
  vtkCurvilinearInSituAdaptor();
  ~vtkCurvilinearInSituAdaptor() override;

  bool Fail(const std::string& message);
  /// Validates a block description; `caller` names the method in messages.
  bool CheckGrid(const char* caller, const int globalDimensions[3], const int offset[3],
    const int dimensions[3], const int ghostLayers[6]);
  /// Builds the block over `coordinates` (ghost arrays included) and drops all fields.
  void SetBlock(const int offset[3], const int dimensions[3], const int ghostLayers[6],
    vtkDataArray* coordinates);
  bool LoadPlugin();
  void MarkModified();
  /// Re-reads the steering file (collective); process 0 reports skipped lines. True when
  /// the entries changed.
  bool UpdateSteering();
  /// Waits, after the step asked for by the steering entry "pause_at_step", until the
  /// steering file changes (or "pause_timeout" seconds, default 300, have passed).
  void PauseIfAsked(long long step);
  /// Sets up the web view: its script, the private folder of its controls (process 0).
  bool StartWeb(std::vector<std::string>& scripts);
  /// True when the web view wants a frame of this step (steering entry "web_every").
  bool WebFrameDue(long long step) const;
  /// Hands the steering entries and the grid to Catalyst and runs the pipelines that want
  /// this step (`force`: all of them, for the web view's frame; `held`: the run holds).
  bool RunPipelines(long long step, double time, bool force, bool held);
  /// Holds the run after the step while the steering entry "paused" is 1, or after the
  /// step "web_pause_at_step", until "resumes" changes (or paused goes back to 0) or
  /// "pause_timeout" seconds have passed (then no hold until the steering changes);
  /// re-renders the step when another entry changes meanwhile. False when Catalyst failed.
  bool HoldWhilePaused(long long step, double time);
  /// Process 0 prints the entries the last steering update changed.
  void LogChanges(long long step) const;

  std::string PluginFileName;
  std::string WebAddress;
  std::string WebFolder;
  vtkSmartPointer<vtkCPProcessor> Processor;
  vtkSmartPointer<vtkCPDataDescription> Description;
  vtkSmartPointer<vtkMultiBlockDataSet> Blocks;
  vtkSmartPointer<vtkStructuredGrid> Block;
  vtkSmartPointer<vtkCurvilinearSteeringFile> Steering;
  std::vector<vtkSmartPointer<vtkDataArray>> Wrapped;
  int Rank = 0;
  int NumberOfRanks = 1;
  long long Cells = 0;
  long long NumberOfSteps = 0;
  long long NumberOfCoProcessedSteps = 0;
  long long PausedAtStep = -1;
  /// A hold timed out: no more holds until the steering changes.
  bool PauseExpired = false;
  double InSituSeconds = 0.0;
  double LastStepSeconds = 0.0;
  std::string LastError;

private:
  vtkCurvilinearInSituAdaptor(const vtkCurvilinearInSituAdaptor&) = delete;
  void operator=(const vtkCurvilinearInSituAdaptor&) = delete;
};

#endif
