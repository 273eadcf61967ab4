// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// PNG and .npy output of ray-cast images (see the header).
#include "vtkCurvilinearImageWriter.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkCurvilinearImageWriter);

//------------------------------------------------------------------------------
vtkCurvilinearImageWriter::vtkCurvilinearImageWriter() = default;
vtkCurvilinearImageWriter::~vtkCurvilinearImageWriter() = default;

//------------------------------------------------------------------------------
void vtkCurvilinearImageWriter::SetImage(vtkFloatArray* rgba, int width, int height)
{
  this->Image = rgba;
  this->Size[0] = width;
  this->Size[1] = height;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearImageWriter::WritePNG(const std::string& path)
{
  const int width = this->Size[0], height = this->Size[1];
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  const float* in = this->Image->GetPointer(0);
  unsigned char* out = rgb->GetPointer(0);
  for (vtkIdType n = 0; n < static_cast<vtkIdType>(width) * height; ++n)
  {
    const float alpha = in[4 * n + 3];
    for (int c = 0; c < 3; ++c)
    {
      const double value = in[4 * n + c] + (1.0 - alpha) * this->Background[c];
      out[3 * n + c] =
        static_cast<unsigned char>(std::lround(255.0 * std::min(1.0, std::max(0.0, value))));
    }
  }
  image->GetPointData()->SetScalars(rgb);
  std::ofstream probe(path, std::ios::binary | std::ios::app);
  if (!probe)
  {
    this->ErrorMessage = "cannot write PNG file '" + path + "'";
    return false;
  }
  probe.close();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode())
  {
    this->ErrorMessage = "cannot write PNG file '" + path + "'";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearImageWriter::WriteNPY(const std::string& path)
{
  const int width = this->Size[0], height = this->Size[1];
  std::ofstream file(path, std::ios::binary);
  if (!file)
  {
    this->ErrorMessage = "cannot write .npy file '" + path + "'";
    return false;
  }
  std::ostringstream header;
  header << "{'descr': '<f4', 'fortran_order': False, 'shape': (" << height << ", " << width
         << ", 4), }";
  std::string text = header.str();
  // Magic (6) + version (2) + length (2) + header, padded with spaces to 64 bytes, '\n'.
  const std::size_t total = 10 + text.size() + 1;
  text.append((64 - total % 64) % 64, ' ');
  text.push_back('\n');
  const std::uint16_t length = static_cast<std::uint16_t>(text.size());
  file.write("\x93NUMPY\x01\x00", 8);
  const char lengthBytes[2] = { static_cast<char>(length & 0xff), static_cast<char>(length >> 8) };
  file.write(lengthBytes, 2);
  file.write(text.data(), static_cast<std::streamsize>(text.size()));
  const float* in = this->Image->GetPointer(0);
  for (int row = height - 1; row >= 0; --row)
  {
    file.write(reinterpret_cast<const char*>(in + 4 * static_cast<long long>(row) * width),
      static_cast<std::streamsize>(4 * sizeof(float)) * width);
  }
  if (!file)
  {
    this->ErrorMessage = "cannot write .npy file '" + path + "'";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearImageWriter::ReadNPY(const std::string& path, std::vector<float>& values,
  int& height, int& width, int& channels, std::string& error)
{
  std::ifstream file(path, std::ios::binary);
  char magic[10];
  if (!file.read(magic, 10) || std::memcmp(magic, "\x93NUMPY", 6) != 0 || magic[6] != 1)
  {
    error = "'" + path + "' is not a version 1 .npy file";
    return false;
  }
  const std::size_t length = static_cast<unsigned char>(magic[8]) |
    (static_cast<std::size_t>(static_cast<unsigned char>(magic[9])) << 8);
  std::string header(length, '\0');
  file.read(&header[0], static_cast<std::streamsize>(length));
  if (header.find("'<f4'") == std::string::npos ||
    header.find("'fortran_order': False") == std::string::npos)
  {
    error = "'" + path + "' is not a C-ordered float32 array";
    return false;
  }
  const auto open = header.find('(');
  long long dims[3] = { 0, 0, 1 };
  int count = 0;
  for (std::size_t p = open + 1; p < header.size() && header[p] != ')' && count < 3;)
  {
    if (std::isdigit(static_cast<unsigned char>(header[p])))
    {
      std::size_t used;
      dims[count++] = std::stoll(header.substr(p), &used);
      p += used;
    }
    else
    {
      ++p;
    }
  }
  if (count < 2 || dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0)
  {
    error = "'" + path + "' does not hold an image (shape " + header.substr(open) + ")";
    return false;
  }
  height = static_cast<int>(dims[0]);
  width = static_cast<int>(dims[1]);
  channels = static_cast<int>(dims[2]);
  values.resize(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  if (!file.read(reinterpret_cast<char*>(values.data()),
        static_cast<std::streamsize>(values.size() * sizeof(float))))
  {
    error = "'" + path + "' is truncated";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkCurvilinearImageWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Image: " << this->Image << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "Background: " << this->Background[0] << ", " << this->Background[1] << ", "
     << this->Background[2] << "\n";
}
