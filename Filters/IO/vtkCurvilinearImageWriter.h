// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvilinearImageWriter
 * @brief   Writes a ray-cast RGBA image as PNG (over a background) and as raw .npy.
 *
 * The ray caster's image is premultiplied RGBA in float with row 0 at the bottom. The PNG
 * is that colour composited over the background, C + (1 - A) background, rounded to 8
 * bits. The .npy is the raw image itself, float32 of shape (height, width, 4) with row 0
 * at the top, which is what accuracy is measured on. ReadNPY reads such a file back (for
 * tests and comparisons).
 */
#ifndef vtkCurvilinearImageWriter_h
#define vtkCurvilinearImageWriter_h

#include "vtkCurvilinearVolumeIOModule.h" // for export macro
#include "vtkObject.h"

#include <string> // for std::string
#include <vector> // for std::vector

class vtkFloatArray;

class VTKCURVILINEARVOLUMEIO_EXPORT vtkCurvilinearImageWriter : public vtkObject
{
public:
  static vtkCurvilinearImageWriter* New();
  vtkTypeMacro(vtkCurvilinearImageWriter, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The image (width * height RGBA tuples, bottom row first) and its size.
  void SetImage(vtkFloatArray* rgba, int width, int height);

  ///@{
  /// Background colour for the PNG (default black).
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  ///@{
  /// Write the files; false with GetErrorMessage() when the file cannot be written.
  bool WritePNG(const std::string& path);
  bool WriteNPY(const std::string& path);
  ///@}

  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /**
   * Reads a float32 (height, width, channels) .npy file; returns false with a message if it
   * is not one. Values are returned in file order (row 0 at the top).
   */
  static bool ReadNPY(const std::string& path, std::vector<float>& values, int& height, int& width,
    int& channels, std::string& error);

protected:
  vtkCurvilinearImageWriter();
  ~vtkCurvilinearImageWriter() override;

private:
  vtkCurvilinearImageWriter(const vtkCurvilinearImageWriter&) = delete;
  void operator=(const vtkCurvilinearImageWriter&) = delete;

  vtkFloatArray* Image = nullptr;
  int Size[2] = { 0, 0 };
  double Background[3] = { 0.0, 0.0, 0.0 };
  std::string ErrorMessage;
};

#endif
