// XML structured grid reader whose expat parser has reparse deferral off (see the header).
#include "vtkCurvilinearXMLStructuredGridReader.h"

#include "vtkBase64Utilities.h"
#include "vtkCurvilinearRayCaster.h"
#include "vtkObjectFactory.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <string>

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
 * The first two words (number of blocks, block size) of the header of a compressed
 * array whose encoded data start at `position` in `path`: header words of `wordSize`
 * bytes, base64 or raw, in the file's byte order. False if the file ends first.
 */
bool ReadBlockHeader(const std::string& path, long long position, bool base64, int wordSize,
  bool bigEndian, unsigned long long words[2])
{
  std::ifstream file(path, std::ios::binary);
  file.seekg(position);
  unsigned char bytes[24] = { 0 };
  if (base64)
  {
    unsigned char text[24];
    if (!file.read(reinterpret_cast<char*>(text), 24))
    {
      return false;
    }
    if (vtkBase64Utilities::DecodeSafely(text, 24, bytes, sizeof(bytes)) < 2u * wordSize)
    {
      return false;
    }
  }
  else if (!file.read(reinterpret_cast<char*>(bytes), 2 * wordSize))
  {
    return false;
  }
  for (int w = 0; w < 2; ++w)
  {
    words[w] = 0;
    for (int b = 0; b < wordSize; ++b)
    {
      const int index = bigEndian ? b : wordSize - 1 - b;
      words[w] = (words[w] << 8) | bytes[w * wordSize + index];
    }
  }
  return true;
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
      vtkErrorMacro("piece extent " << piece[0] << " " << piece[1] << " " << piece[2] << " "
                                    << piece[3] << " " << piece[4] << " " << piece[5]
                                    << " is empty or outside the whole extent " << whole[0]
                                    << " " << whole[1] << " " << whole[2] << " " << whole[3]
                                    << " " << whole[4] << " " << whole[5]);
      return 0;
    }
    points *= static_cast<long long>(whole[2 * a + 1]) - whole[2 * a] + 1;
  }
  // The output is allocated for the whole extent: 3 floats per point at the very least.
  const long long limit = vtkCurvilinearRayCaster::GetMemoryLimit();
  if (points > limit / 12)
  {
    vtkErrorMacro("the whole extent has " << points << " points, whose coordinates alone need "
                                          << vtkCurvilinearRayCaster::FormatBytes(12 * points)
                                          << " (as float), more than the "
                                          << vtkCurvilinearRayCaster::FormatBytes(limit)
                                          << " this process may still allocate");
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
  // as it reads it: a header claiming billions of blocks is a hang. Its blocks must fit in
  // what follows in the file.
  vtkXMLDataElement* root = this->XMLParser ? this->XMLParser->GetRootElement() : nullptr;
  if (root && root->GetAttribute("compressor") && this->FileName)
  {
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
        unsigned long long words[2] = { 0, 0 };
        const double available = (fileSize - position) * (base64 ? 0.75 : 1.0);
        if (!ReadBlockHeader(this->FileName, position, base64, wordSize, bigEndian, words) ||
          static_cast<double>(words[0]) * wordSize > available ||
          static_cast<double>(words[1]) > vtkCurvilinearRayCaster::GetMemoryLimit() / 4.0)
        {
          vtkErrorMacro("the compressed array '"
            << name << "' in the " << section << " claims " << words[0] << " blocks of "
            << words[1] << " bytes, which the rest of the file ("
            << std::max(0LL, fileSize - position) << " bytes) or the memory cannot hold");
          return 0;
        }
      }
    }
  }
  vtkXMLDataElement* ePoints = ePiece->FindNestedElementWithName("Points");
  vtkXMLDataElement* coordinates =
    ePoints && ePoints->GetNumberOfNestedElements() > 0 ? ePoints->GetNestedElement(0) : nullptr;
  int components = 1;
  if (coordinates && coordinates->GetScalarAttribute("NumberOfComponents", components) &&
    components != 3)
  {
    vtkErrorMacro("the Points array '" << (coordinates->GetAttribute("Name")
                                             ? coordinates->GetAttribute("Name")
                                             : "")
                                       << "' has " << components
                                       << " components; point coordinates need 3");
    return 0;
  }
  if (coordinates && !coordinates->GetAttribute("NumberOfComponents"))
  {
    vtkErrorMacro("the Points array has no NumberOfComponents (1 by default); point "
                  "coordinates need 3");
    return 0;
  }
  return this->Superclass::ReadPiece(ePiece);
}

//------------------------------------------------------------------------------
void vtkCurvilinearXMLStructuredGridReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
