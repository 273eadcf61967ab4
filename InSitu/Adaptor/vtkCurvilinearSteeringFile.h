// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearSteeringFile
 * @brief   Parameters a user changes while a simulation runs, read from a small text file.
 *
 * Legacy Catalyst has no channel that carries values back to the simulation (Catalyst
 * Live only steers proxies inside the Catalyst pipeline), so steering goes through a file
 * the adaptor re-reads between steps: a user edits it (by hand, a script, or over ssh on
 * the machine the simulation runs on) and the next step sees the new values. The file holds
 * one `name = value [value ...]` per line; `#` starts a comment. Names are free: the
 * simulation asks for the ones it knows (GetValue), and every entry is also handed to the
 * Catalyst scripts as a field-data array of the data description, so a script can steer
 * its own pipeline (transfer function, camera) with entries nobody else reads.
 *
 * Under MPI, process 0 reads the file and broadcasts its text, so every process switches
 * to new values at the same step (otherwise the ranks of one domain would run with
 * different parameters). Reading costs one small broadcast per step; nothing is parsed
 * unless the text changed.
 *
 * A second file, the overlay (SetOverlayFileName), is read the same way after the first:
 * it is written by a program, the web view's server (InSitu/Web), so that the page's
 * controls travel the same channel and reach every process at the same step; its entries
 * replace those of the same name in the first file.
 *
 * Not a configuration format: no quoting, no sections, values are numbers.
 */
#ifndef vtkCurvilinearSteeringFile_h
#define vtkCurvilinearSteeringFile_h

#include "vtkCurvilinearVolumeInSituModule.h" // for export macro
#include "vtkObject.h"

#include <map>    // for the parsed entries
#include <string> // for the file name and text
#include <vector> // for the values of an entry

class vtkFieldData;
class vtkMultiProcessController;

class VTKCURVILINEARVOLUMEINSITU_EXPORT vtkCurvilinearSteeringFile : public vtkObject
{
public:
  static vtkCurvilinearSteeringFile* New();
  vtkTypeMacro(vtkCurvilinearSteeringFile, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read; empty (the default) means no steering.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// The overlay file, read after FileName (empty, the default: none). Only process 0's
  /// value counts: it reads, the others receive.
  vtkSetStdStringFromCharMacro(OverlayFileName);
  vtkGetCharFromStdStringMacro(OverlayFileName);
  ///@}

  ///@{
  /// Processes that read the file together (process 0 reads, all receive); null (the
  /// default) for a serial run.
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /**
   * Reads the file again (collective when there is a controller). Returns true when its
   * content changed since the last call, and then replaces every entry; a missing file
   * counts as empty. A line that is not `name = numbers` is skipped and reported in
   * GetLastProblem().
   */
  bool Update();

  /// The values of an entry; false (and `values` untouched) when the file has none.
  bool GetValues(const std::string& name, std::vector<double>& values) const;

  /// The first value of an entry, or `fallback` when the file has none.
  double GetValue(const std::string& name, double fallback) const;

  /// Every entry as a vtkDoubleArray named after it, added to (replacing in) `data`.
  void AddTo(vtkFieldData* data) const;

  /// Names of all entries.
  std::vector<std::string> GetNames() const;

  /// Names of the entries the last Update that returned true added, changed or removed.
  const std::vector<std::string>& GetChangedNames() const { return this->ChangedNames; }

  /// What was wrong with the last text read (empty when nothing was).
  const std::string& GetLastProblem() const { return this->LastProblem; }

protected:
  vtkCurvilinearSteeringFile();
  ~vtkCurvilinearSteeringFile() override;

  /// Process 0's text of the file, broadcast to the others.
  std::string ReadShared() const;
  void Parse(const std::string& text);
  /// Fills ChangedNames from the entries before and after a Parse.
  void FindChanges(const std::map<std::string, std::vector<double>>& before);

  std::string FileName;
  std::string OverlayFileName;
  vtkMultiProcessController* Controller = nullptr;
  std::string Text;
  bool EverRead = false;
  std::map<std::string, std::vector<double>> Entries;
  std::vector<std::string> ChangedNames;
  std::string LastProblem;

private:
  vtkCurvilinearSteeringFile(const vtkCurvilinearSteeringFile&) = delete;
  void operator=(const vtkCurvilinearSteeringFile&) = delete;
};

#endif
