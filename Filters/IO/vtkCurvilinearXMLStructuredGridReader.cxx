// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// XML structured grid reader whose expat parser has reparse deferral off (see the header).
#include "vtkCurvilinearXMLStructuredGridReader.h"

#include "vtkBase64Utilities.h"
#include "vtkCurvilinearSystem.h"
#include "vtkObjectFactory.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <dlfcn.h>

namespace
{
/// vtkXMLDataParser whose expat parser is told not to defer reparsing.
class NonDeferringDataParser : public vtkXMLDataParser
{
public:
  static NonDeferringDataParser* New();
  vtkTypeMacro(NonDeferringDataParser, vtkXMLDataParser);

protected:
  int CreateParser() override
  {
    const int created = this->Superclass::CreateParser();
    // XML_Bool XML_SetReparseDeferralEnabled(XML_Parser, XML_Bool), expat >= 2.6 and
    // Debian's 2.5.0-1+deb12u2 backport; absent (and not needed) before.
    using SetDeferral = unsigned char (*)(void*, unsigned char);
    static const auto setDeferral =
      reinterpret_cast<SetDeferral>(dlsym(RTLD_DEFAULT, "XML_SetReparseDeferralEnabled"));
    if (created && this->Parser && setDeferral)
    {
      setDeferral(this->Parser, 0);
    }
    return created;
  }
};
vtkStandardNewMacro(NonDeferringDataParser);

/**
 * The first `count` words of the header of a compressed array whose encoded data start at
 * `position` in `path` (number of blocks, block size, size of the last block when partial,
 * else 0, all uncompressed; then the compressed size of each block): header words of
 * `wordSize` bytes, base64 or raw, in the file's byte order. False if the file ends first.
 */
bool ReadBlockHeader(const std::string& path, long long position, bool base64, int wordSize,
  bool bigEndian, std::size_t count, std::vector<unsigned long long>& words)
{
  std::ifstream file(path, std::ios::binary);
  file.seekg(position);
  const std::size_t size = count * wordSize;
  std::vector<unsigned char> bytes(size);
  if (base64)
  {
    // The header is encoded on its own: 4 characters for each 3 bytes, the last padded.
    std::vector<unsigned char> text((size + 2) / 3 * 4);
    if (!file.read(
          reinterpret_cast<char*>(text.data()), static_cast<std::streamsize>(text.size())) ||
      vtkBase64Utilities::DecodeSafely(text.data(), text.size(), bytes.data(), size) < size)
    {
      return false;
    }
  }
  else if (!file.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
  {
    return false;
  }
  words.assign(count, 0);
  for (std::size_t w = 0; w < count; ++w)
  {
    for (int b = 0; b < wordSize; ++b)
    {
      const int index = bigEndian ? b : wordSize - 1 - b;
      words[w] = (words[w] << 8) | bytes[w * wordSize + index];
    }
  }
  return true;
}

/// A count held in a double (possibly beyond any integer type), written as an integer.
std::string Count(double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.0f", value);
  return text;
}
} // namespace

vtkStandardNewMacro(vtkCurvilinearXMLStructuredGridReader);

//------------------------------------------------------------------------------
void vtkCurvilinearXMLStructuredGridReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = NonDeferringDataParser::New();
}

//------------------------------------------------------------------------------
int vtkCurvilinearXMLStructuredGridReader::ReadPiece(vtkXMLDataElement* ePiece)
{
  vtkXMLDataElement* grid = ePiece->GetParent();
  int whole[6] = { 0, -1, 0, -1, 0, -1 }, piece[6] = { 0, -1, 0, -1, 0, -1 };
  if (!grid || grid->GetVectorAttribute("WholeExtent", 6, whole) != 6 ||
    ePiece->GetVectorAttribute("Extent", 6, piece) != 6)
  {
    vtkErrorMacro("the StructuredGrid element needs a WholeExtent and each Piece an Extent "
                  "of 6 integers");
    return 0;
  }
  long long points = 1;
  for (int a = 0; a < 3; ++a)
  {
    if (piece[2 * a] < whole[2 * a] || piece[2 * a + 1] > whole[2 * a + 1] ||
      piece[2 * a] > piece[2 * a + 1])
    {
      vtkErrorMacro("piece extent "
        << piece[0] << " " << piece[1] << " " << piece[2] << " " << piece[3] << " " << piece[4]
        << " " << piece[5] << " is empty or outside the whole extent " << whole[0] << " "
        << whole[1] << " " << whole[2] << " " << whole[3] << " " << whole[4] << " " << whole[5]);
      return 0;
    }
    points *= static_cast<long long>(whole[2 * a + 1]) - whole[2 * a] + 1;
  }
  // The output is allocated for the whole extent: 3 floats per point at the very least.
  const long long limit = vtkCurvilinearSystem::GetMemoryLimit();
  if (points > limit / 12)
  {
    vtkErrorMacro("the whole extent has "
      << points << " points, whose coordinates alone need "
      << vtkCurvilinearSystem::FormatBytes(12 * points) << " (as float), more than the "
      << vtkCurvilinearSystem::FormatBytes(limit) << " this process may still allocate");
    return 0;
  }
  // VTK replaces, and frees, an array when another of the same name follows, and then
  // reads into the freed one.
  for (const char* section : { "PointData", "CellData" })
  {
    vtkXMLDataElement* eData = ePiece->FindNestedElementWithName(section);
    std::set<std::string> names;
    for (int n = 0; eData && n < eData->GetNumberOfNestedElements(); ++n)
    {
      const char* name = eData->GetNestedElement(n)->GetAttribute("Name");
      if (name && !names.insert(name).second)
      {
        vtkErrorMacro("the " << section << " has two arrays named '" << name << "'");
        return 0;
      }
    }
  }
  // Compressed arrays start with a header of block counts and sizes, which VTK allocates
  // as it reads it: a header claiming billions of blocks is a hang, and VTK allocates each
  // block's claimed uncompressed and compressed size. The header and the compressed blocks
  // must fit in what follows in the file, and the uncompressed bytes in the array (at most
  // 8 bytes per value of the piece).
  vtkXMLDataElement* root = this->XMLParser ? this->XMLParser->GetRootElement() : nullptr;
  int extent[6];
  if (root && root->GetAttribute("compressor") && this->FileName &&
    ePiece->GetVectorAttribute("Extent", 6, extent) == 6)
  {
    double points = 1.0, cells = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      const double span = static_cast<double>(extent[2 * a + 1]) - extent[2 * a];
      points *= std::max(0.0, span + 1.0);
      cells *= std::max(1.0, span);
    }
    const char* headerType = root->GetAttribute("header_type");
    const int wordSize = headerType && std::string(headerType) == "UInt64" ? 8 : 4;
    const char* byteOrder = root->GetAttribute("byte_order");
    const bool bigEndian = byteOrder && std::string(byteOrder) == "BigEndian";
    vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData");
    const char* encoding = appended ? appended->GetAttribute("encoding") : nullptr;
    std::ifstream file(this->FileName, std::ios::binary | std::ios::ate);
    const long long fileSize = static_cast<long long>(file.tellg());
    for (const char* section : { "PointData", "CellData", "Points" })
    {
      vtkXMLDataElement* eData = ePiece->FindNestedElementWithName(section);
      for (int n = 0; eData && n < eData->GetNumberOfNestedElements(); ++n)
      {
        vtkXMLDataElement* array = eData->GetNestedElement(n);
        const char* format = array->GetAttribute("format");
        const char* name = array->GetAttribute("Name") ? array->GetAttribute("Name") : "";
        long long position = -1;
        bool base64 = true;
        if (format && std::string(format) == "binary")
        {
          // The encoded data follow the element's start tag.
          file.clear();
          file.seekg(array->GetXMLByteIndex());
          std::string tag;
          std::getline(file, tag, '>');
          char c = ' ';
          while (file.get(c) && std::isspace(static_cast<unsigned char>(c)))
          {
          }
          position = static_cast<long long>(file.tellg()) - 1;
        }
        else if (format && std::string(format) == "appended")
        {
          long long offset = -1;
          array->GetScalarAttribute("offset", offset);
          base64 = encoding && std::string(encoding) == "base64";
          position = offset < 0 ? -1 : this->XMLParser->GetAppendedDataPosition() + offset;
        }
        if (position < 0)
        {
          continue;
        }
        int components = 1;
        array->GetScalarAttribute("NumberOfComponents", components);
        const double arrayBytes =
          8.0 * (std::string(section) == "CellData" ? cells : points) * std::max(1, components);
        std::vector<unsigned long long> words;
        const double available = (fileSize - position) * (base64 ? 0.75 : 1.0);
        bool fits =
          ReadBlockHeader(this->FileName, position, base64, wordSize, bigEndian, 3, words);
        const double blocks = fits ? static_cast<double>(words[0]) : 0.0;
        const double uncompressed =
          blocks == 0.0 ? 0.0 : (blocks - 1.0) * words[1] + (words[2] ? words[2] : words[1]);
        fits = fits && (3.0 + blocks) * wordSize <= available &&
          words[1] <= vtkCurvilinearSystem::GetMemoryLimit() / 4.0 && uncompressed <= arrayBytes;
        double compressed = 0.0;
        if (fits)
        {
          fits = ReadBlockHeader(this->FileName, position, base64, wordSize, bigEndian,
            3 + static_cast<std::size_t>(blocks), words);
          for (std::size_t b = 3; fits && b < words.size(); ++b)
          {
            compressed += static_cast<double>(words[b]);
          }
          fits = fits && (3.0 + blocks) * wordSize + compressed <= available;
        }
        if (!fits)
        {
          vtkErrorMacro("the compressed array '"
            << name << "' in the " << section << " claims " << Count(blocks) << " blocks of "
            << (words.size() > 1 ? words[1] : 0) << " bytes (the last "
            << (words.size() > 2 ? words[2] : 0) << ") compressed to " << Count(compressed)
            << " bytes, which the rest of the file (" << std::max(0LL, fileSize - position)
            << " bytes), the array (at most " << Count(arrayBytes)
            << " bytes) or the memory cannot hold");
          return 0;
        }
      }
    }
  }
  vtkXMLDataElement* ePoints = ePiece->FindNestedElementWithName("Points");
  vtkXMLDataElement* coordinates =
    ePoints && ePoints->GetNumberOfNestedElements() > 0 ? ePoints->GetNestedElement(0) : nullptr;
  if (coordinates)
  {
    // VTK reads an unparsable count ("/", "-") as no count, then copies the coordinates
    // into an array it never allocated.
    const char* declared = coordinates->GetAttribute("NumberOfComponents");
    const char* name = coordinates->GetAttribute("Name");
    int components = 0;
    if (!declared)
    {
      vtkErrorMacro("the Points array has no NumberOfComponents (1 by default); point "
                    "coordinates need 3");
      return 0;
    }
    if (!coordinates->GetScalarAttribute("NumberOfComponents", components) || components != 3)
    {
      vtkErrorMacro("the Points array '" << (name ? name : "") << "' has NumberOfComponents '"
                                         << declared << "'; point coordinates need 3");
      return 0;
    }
  }
  return this->Superclass::ReadPiece(ePiece);
}

//------------------------------------------------------------------------------
void vtkCurvilinearXMLStructuredGridReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
