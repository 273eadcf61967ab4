// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// cvexample: writes the example terrain-plume grid (vtkTerrainPlumeSource) as .vts
// (inline binary, so that any VTK or ParaView reads it).
//
//   cvexample OUT.vts [--dimensions NX NY NZ] [--offset X Y Z] [--double]
#include "vtkNew.h"
#include "vtkTerrainPlumeSource.h"
#include "vtkXMLStructuredGridWriter.h"

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  std::string output;
  vtkNew<vtkTerrainPlumeSource> source;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--dimensions" && a + 3 < argc)
    {
      source->SetDimensions(std::atoi(argv[a + 1]), std::atoi(argv[a + 2]), std::atoi(argv[a + 3]));
      a += 3;
    }
    else if (arg == "--offset" && a + 3 < argc)
    {
      source->SetOffset(std::atof(argv[a + 1]), std::atof(argv[a + 2]), std::atof(argv[a + 3]));
      a += 3;
    }
    else if (arg == "--double")
    {
      source->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    }
    else if (output.empty() && arg[0] != '-')
    {
      output = arg;
    }
    else
    {
      std::cerr << "usage: cvexample OUT.vts [--dimensions NX NY NZ] [--offset X Y Z] [--double]\n";
      return 1;
    }
  }
  if (output.empty())
  {
    std::cerr << "usage: cvexample OUT.vts [--dimensions NX NY NZ] [--offset X Y Z] [--double]\n";
    return 1;
  }
  const int* dims = source->GetDimensions();
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    std::cerr << "cvexample: error: dimensions must be at least 2 along each axis\n";
    return 1;
  }
  vtkNew<vtkXMLStructuredGridWriter> writer;
  writer->SetFileName(output.c_str());
  // Inline binary rather than VTK's default appended data: Debian 12's libexpat breaks
  // stock VTK 9.2 readers (ParaView's too) on appended data, and the file is for them.
  writer->SetDataModeToBinary();
  writer->SetInputConnection(source->GetOutputPort());
  if (!writer->Write())
  {
    std::cerr << "cvexample: error: cannot write '" << output << "'\n";
    return 1;
  }
  return 0;
}
