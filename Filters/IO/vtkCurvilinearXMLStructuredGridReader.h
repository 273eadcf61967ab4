// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearXMLStructuredGridReader
 * @brief   vtkXMLStructuredGridReader that works with Debian 12's patched libexpat.
 *
 * Debian 12's security updates of libexpat (2.5.0-1+deb12u2 and later) enable "reparse
 * deferral", with which VTK 9.2's XML readers fail on files with appended data (VTK's
 * default when writing) with "junk after document element": the reader stops feeding the
 * parser at the appended section, and a deferring parser has not yet seen the end of the
 * header. This reader gives its parser reparse deferral off, through
 * XML_SetReparseDeferralEnabled when the libexpat in the process has it (looked up at run
 * time, so it also runs with an older libexpat that has neither the function nor the
 * problem). Everything else is vtkXMLStructuredGridReader.
 *
 * @sa vtkXMLStructuredGridReader
 */
#ifndef vtkCurvilinearXMLStructuredGridReader_h
#define vtkCurvilinearXMLStructuredGridReader_h

#include "vtkCurvilinearVolumeIOModule.h" // for export macro
#include "vtkXMLStructuredGridReader.h"

class VTKCURVILINEARVOLUMEIO_EXPORT vtkCurvilinearXMLStructuredGridReader
  : public vtkXMLStructuredGridReader
{
public:
  static vtkCurvilinearXMLStructuredGridReader* New();
  vtkTypeMacro(vtkCurvilinearXMLStructuredGridReader, vtkXMLStructuredGridReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkCurvilinearXMLStructuredGridReader() = default;
  ~vtkCurvilinearXMLStructuredGridReader() override = default;

  void CreateXMLParser() override;
  /// Refuses, with an error and before anything is allocated, a piece VTK would read out
  /// of bounds or could not hold: Points without 3 components, a piece extent outside
  /// the whole extent, more points than this process may allocate.
  int ReadPiece(vtkXMLDataElement* ePiece) override;

private:
  vtkCurvilinearXMLStructuredGridReader(const vtkCurvilinearXMLStructuredGridReader&) = delete;
  void operator=(const vtkCurvilinearXMLStructuredGridReader&) = delete;
};

#endif
