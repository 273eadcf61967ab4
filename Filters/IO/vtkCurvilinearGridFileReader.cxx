// Reads and checks curvilinear grid files (see the header).
#include "vtkCurvilinearGridFileReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCurvilinearRayCaster.h"
#include "vtkCurvilinearXMLStructuredGridReader.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkStructuredGrid.h"
#include "vtkStructuredGridReader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <utility>
#include <vector>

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
        // Keep the message itself, without VTK's "ERROR: In file, line N\nClass (0x...): "
        // preamble.
        std::string& first = collector->First;
        if (first.compare(0, 4, "ERRO") == 0 || first.compare(0, 4, "Warn") == 0)
        {
          const auto newline = first.find('\n');
          const auto object = first.find("): ", newline == std::string::npos ? 0 : newline);
          if (newline != std::string::npos && object != std::string::npos)
          {
            first.erase(0, object + 3);
          }
        }
        const auto end = first.find_last_not_of("\n ");
        first.erase(end == std::string::npos ? 0 : end + 1);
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

/// One of the binary PLOT3D layouts vtkMultiBlockPLOT3DReader can auto-detect.
struct Plot3DLayout
{
  bool BigEndian, Records, MultiGrid, TwoD, Double, Blanking;
  std::vector<std::array<long long, 3>> Dimensions; // per block, from the geometry file
};

/// Reads the 32-bit integers at `offset`; false past the end of the file.
bool ReadInts(std::ifstream& file, long long offset, bool bigEndian, int count, long long* values)
{
  file.clear();
  file.seekg(offset);
  for (int n = 0; n < count; ++n)
  {
    unsigned char b[4];
    if (!file.read(reinterpret_cast<char*>(b), 4))
    {
      return false;
    }
    const std::uint32_t u = bigEndian
      ? (std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | b[3])
      : (std::uint32_t(b[3]) << 24 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[1]) << 8 | b[0]);
    values[n] = static_cast<std::int32_t>(u);
  }
  return true;
}

/// Parses the header of a PLOT3D file in `layout` (blocks and their dimensions; the
/// solution file's header has the same shape as the geometry's). Returns the offset of
/// the first block's data, or -1 if the header does not fit the file or gives dimensions
/// that are not positive or whose data alone would exceed the file size.
long long ParsePlot3DHeader(std::ifstream& file, long long fileSize, const Plot3DLayout& layout,
  std::vector<std::array<long long, 3>>& dimensions)
{
  const long long record = layout.Records ? 8 : 0;
  long long offset = layout.Records ? 4 : 0;
  long long blocks = 1;
  if (layout.MultiGrid)
  {
    if (!ReadInts(file, offset, layout.BigEndian, 1, &blocks) || blocks < 1 ||
      blocks > fileSize / 8)
    {
      return -1;
    }
    offset += 4 + record;
  }
  const int axes = layout.TwoD ? 2 : 3;
  dimensions.assign(static_cast<std::size_t>(blocks), { 1, 1, 1 });
  for (auto& dims : dimensions)
  {
    long long values[3] = { 1, 1, 1 };
    if (!ReadInts(file, offset, layout.BigEndian, axes, values))
    {
      return -1;
    }
    long long points = 1;
    for (int a = 0; a < axes; ++a)
    {
      if (values[a] < 1 || values[a] > fileSize)
      {
        return -1;
      }
      dims[a] = values[a];
      points *= values[a];
      if (points > fileSize)
      {
        return -1;
      }
    }
    offset += 4 * axes;
  }
  return offset + (layout.Records ? 4 : 0);
}

/// The lengths of the records of one block of the geometry (one record) or solution
/// (the 4 reals, then the values) file, for dims and layout.
std::vector<long long> Plot3DRecords(
  const Plot3DLayout& layout, const std::array<long long, 3>& dims, bool solution)
{
  const long long precision = layout.Double ? 8 : 4, points = dims[0] * dims[1] * dims[2];
  if (solution)
  {
    return { 4 * precision, (layout.TwoD ? 4 : 5) * precision * points };
  }
  return { (layout.TwoD ? 2 : 3) * precision * points + (layout.Blanking ? 4 * points : 0) };
}

/**
 * With Fortran records, whether every record of the file is framed by its length: the
 * header's (block count, dimensions), then each block's records (Plot3DRecords).
 * vtkMultiBlockPLOT3DReader asserts on a record whose markers disagree.
 */
bool RecordsFramed(std::ifstream& file, const Plot3DLayout& layout,
  const std::vector<std::array<long long, 3>>& dimensions, bool solution)
{
  auto framed = [&file, &layout](long long start, long long length) {
    long long head = -1, tail = -1;
    return ReadInts(file, start, layout.BigEndian, 1, &head) &&
      ReadInts(file, start + 4 + length, layout.BigEndian, 1, &tail) && head == length &&
      tail == length;
  };
  long long start = 0;
  if (layout.MultiGrid)
  {
    if (!framed(0, 4))
    {
      return false;
    }
    start = 12;
  }
  const long long header = 4LL * (layout.TwoD ? 2 : 3) * static_cast<long long>(dimensions.size());
  if (!framed(start, header))
  {
    return false;
  }
  start += header + 8;
  for (const auto& dims : dimensions)
  {
    for (const long long length : Plot3DRecords(layout, dims, solution))
    {
      if (!framed(start, length))
      {
        return false;
      }
      start += length + 8;
    }
  }
  return true;
}

/// Checks a PLOT3D geometry file (and its solution file) against their sizes before
/// vtkMultiBlockPLOT3DReader reads them: it trusts the dimensions in the header and
/// crashes on files shorter than they say. An error message naming the file, or empty.
std::string CheckPlot3DSizes(const std::string& xyz, const std::string& q)
{
  std::ifstream geometry(xyz, std::ios::binary | std::ios::ate);
  const long long geometrySize = static_cast<long long>(geometry.tellg());
  std::vector<Plot3DLayout> matches;
  for (int bits = 0; bits < 64; ++bits)
  {
    Plot3DLayout layout{ (bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0,
      (bits & 16) != 0, (bits & 32) != 0, {} };
    long long offset = ParsePlot3DHeader(geometry, geometrySize, layout, layout.Dimensions);
    if (offset < 0)
    {
      continue;
    }
    for (const auto& dims : layout.Dimensions)
    {
      offset += Plot3DRecords(layout, dims, false)[0] + (layout.Records ? 8 : 0);
    }
    if (offset == geometrySize &&
      (!layout.Records || RecordsFramed(geometry, layout, layout.Dimensions, false)))
    {
      matches.push_back(layout);
    }
  }
  if (matches.empty())
  {
    return "PLOT3D geometry file '" + xyz + "' (" + std::to_string(geometrySize) +
      " bytes) is truncated or not PLOT3D: no binary PLOT3D layout (byte order, Fortran "
      "records, blocks, 2D/3D, precision, blanking) gives dimensions that match its size";
  }
  if (q.empty())
  {
    return std::string();
  }
  // The solution file: blocks and dimensions as in the geometry, then per block 4
  // reals (Mach, angle of attack, Reynolds number, time) and 5 (4 in 2D) values per point.
  std::ifstream solution(q, std::ios::binary | std::ios::ate);
  const long long solutionSize = static_cast<long long>(solution.tellg());
  for (const Plot3DLayout& layout : matches)
  {
    std::vector<std::array<long long, 3>> dimensions;
    long long offset = ParsePlot3DHeader(solution, solutionSize, layout, dimensions);
    if (offset < 0 || dimensions != layout.Dimensions)
    {
      continue;
    }
    for (const auto& dims : dimensions)
    {
      const std::vector<long long> records = Plot3DRecords(layout, dims, true);
      offset += records[0] + records[1] + (layout.Records ? 16 : 0);
    }
    if (offset <= solutionSize &&
      (!layout.Records || RecordsFramed(solution, layout, dimensions, true)))
    {
      return std::string();
    }
  }
  const auto& dims = matches.front().Dimensions.front();
  return "PLOT3D solution file '" + q + "' (" + std::to_string(solutionSize) +
    " bytes) does not fit the geometry file '" + xyz + "' (" +
    std::to_string(matches.front().Dimensions.size()) + " block(s), the first " +
    std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
    "): other dimensions, or shorter than their values need";
}

/**
 * A strict scan of a legacy .vtk structured grid file, run before VTK 9.2's
 * vtkStructuredGridReader reads it. That reader trusts what it reads: it takes every word
 * beginning with "field" (an array named field_x, "0.5FIELD" where a number runs into it,
 * binary bytes) for field data and crashes when no readable field data follows; it
 * crashes on arrays it cannot read, and allocates whatever counts a file claims. This
 * scan accepts only what the format describes, with every count consistent with the
 * grid and with the file's size, and every ASCII value a number: a file it accepts is
 * one VTK reads as written. Anything else gives an error naming the file and the place.
 */
class LegacyScan
{
public:
  explicit LegacyScan(const std::string& path)
    : Path(path)
    , File(path, std::ios::binary | std::ios::ate)
  {
    this->FileSize = static_cast<long long>(this->File.tellg());
    this->File.seekg(0);
  }

  std::string Run()
  {
    std::string line, word;
    std::getline(this->File, line); // "# vtk DataFile Version x.y"
    std::getline(this->File, line); // title
    if (!this->Word(word) || (word != "ascii" && word != "binary"))
    {
      return this->Error("the third line must be ASCII or BINARY");
    }
    this->Binary = word == "binary";
    if (!this->Word(word) || word != "dataset" || !this->Word(word) || word != "structured_grid")
    {
      return this->Error("expected DATASET STRUCTURED_GRID");
    }
    long long points = -1, cells = -1;
    bool pointsRead = false;
    std::string section; // "", "point_data" or "cell_data"
    while (this->Word(word))
    {
      if (word == "field")
      {
        this->File.clear();
        this->FieldKeywords.push_back(static_cast<long long>(this->File.tellg()) - 5);
        if (!this->FieldData())
        {
          return this->Message;
        }
      }
      else if (word == "metadata")
      {
        this->SkipMetadata();
      }
      else if (section.empty() && (word == "dimensions" || word == "extent"))
      {
        long long e[6] = { 0, 0, 0, 0, 0, 0 };
        const bool extent = word == "extent";
        for (int n = 0; n < (extent ? 6 : 3); ++n)
        {
          if (!this->Integer(e[n], -(1LL << 31), (1LL << 31) - 1))
          {
            return this->Error("DIMENSIONS or EXTENT needs integers");
          }
        }
        const long long limit = vtkCurvilinearRayCaster::GetMemoryLimit();
        const long long d[3] = { extent ? e[1] - e[0] + 1 : e[0], extent ? e[3] - e[2] + 1 : e[1],
          extent ? e[5] - e[4] + 1 : e[2] };
        if (d[0] < 1 || d[1] < 1 || d[2] < 1 ||
          12.0 * d[0] * d[1] * d[2] > static_cast<double>(limit))
        {
          return this->Error("the dimensions " + std::to_string(d[0]) + " x " +
            std::to_string(d[1]) + " x " + std::to_string(d[2]) +
            " are not positive or give more points than this process may allocate (" +
            vtkCurvilinearRayCaster::FormatBytes(limit) + ")");
        }
        points = d[0] * d[1] * d[2];
        cells = std::max(1LL, d[0] - 1) * std::max(1LL, d[1] - 1) * std::max(1LL, d[2] - 1);
      }
      else if (section.empty() && word == "points")
      {
        long long count = 0;
        std::string type;
        if (points < 0 || pointsRead || !this->Integer(count, 0, points) || count != points ||
          !this->Word(type))
        {
          return this->Error(
            "POINTS must follow DIMENSIONS, once, with as many points as they give");
        }
        if (!this->Values(3 * count, type, "the points"))
        {
          return this->Message;
        }
        pointsRead = true;
      }
      else if (word == "point_data" || word == "cell_data")
      {
        long long count = -1;
        const long long expected = word == "point_data" ? points : cells;
        if (!pointsRead || !this->Integer(count, 0, expected) || count != expected)
        {
          return this->Error(word + " must follow the points and give the number of " +
            (word == "point_data" ? "points (" : "cells (") + std::to_string(expected) + ")");
        }
        section = word;
        this->Tuples = count;
      }
      else if (!section.empty() && !this->Attribute(word))
      {
        return this->Message;
      }
      else if (section.empty())
      {
        return this->Error("unexpected word '" + word + "' in the grid's geometry");
      }
    }
    if (!pointsRead)
    {
      return this->Error("no DIMENSIONS and POINTS");
    }
    if (this->NulByte)
    {
      return this->Error("a NUL byte in a word (VTK 9.2's legacy reader reads words as C "
                         "strings, which end there, and then misreads the file)");
    }
    return this->OtherFieldWords();
  }

private:
  /**
   * VTK's information pass reads the whole file word by word (binary bytes too) and takes
   * every word beginning with "field" for field data: any such word other than the FIELD
   * keywords the scan accepted (an array named field_x, bytes of binary data) is refused.
   */
  std::string OtherFieldWords()
  {
    std::ifstream raw(this->Path, std::ios::binary);
    std::vector<char> buffer(1 << 20);
    long long base = 0;
    char previous = '\n';
    const char* pattern = "field";
    while (raw)
    {
      raw.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      const long long got = raw.gcount();
      for (long long n = 0; n < got; ++n)
      {
        const char c = buffer[n];
        if (std::tolower(static_cast<unsigned char>(c)) == 'f' &&
          std::isspace(static_cast<unsigned char>(previous)))
        {
          // Compare the next 4 bytes, which may lie in the next buffer.
          const long long start = base + n;
          char next[5] = { 0, 0, 0, 0, 0 };
          bool match = true;
          if (n + 5 <= got)
          {
            std::copy(buffer.data() + n, buffer.data() + n + 5, next);
          }
          else
          {
            std::ifstream probe(this->Path, std::ios::binary);
            probe.seekg(start);
            probe.read(next, 5);
            match = probe.gcount() == 5;
          }
          for (int k = 0; match && k < 5; ++k)
          {
            match = std::tolower(static_cast<unsigned char>(next[k])) == pattern[k];
          }
          if (match &&
            std::find(this->FieldKeywords.begin(), this->FieldKeywords.end(), start) ==
              this->FieldKeywords.end())
          {
            this->File.clear();
            this->File.seekg(start);
            return this->Error("a word beginning with 'field' that is not field data (an array "
                               "named so, or binary data): VTK 9.2's legacy reader takes every "
                               "such word for field data and crashes on it");
          }
        }
        previous = c;
      }
      base += got;
    }
    return std::string();
  }

  /// Notes where a word that field data consumes starts (it was read `before` words ago:
  /// only the last word read is located exactly, so `before` is 0 or 1).
  void Consumed(const std::string& word, int before)
  {
    this->File.clear();
    const long long end = static_cast<long long>(this->File.tellg());
    if (before == 0)
    {
      this->FieldKeywords.push_back(end - static_cast<long long>(word.size()));
      return;
    }
    // The name, then whitespace, then the array count just read: search back for it.
    std::ifstream raw(this->Path, std::ios::binary);
    const long long from = std::max(0LL, end - 600);
    std::string window(static_cast<std::size_t>(end - from), '\0');
    raw.seekg(from);
    raw.read(&window[0], static_cast<std::streamsize>(window.size()));
    std::string lower = window;
    for (char& c : lower)
    {
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    const auto at = lower.rfind(word);
    if (at != std::string::npos)
    {
      this->FieldKeywords.push_back(from + static_cast<long long>(at));
    }
  }

  std::string Error(const std::string& what)
  {
    this->File.clear();
    const long long at = static_cast<long long>(this->File.tellg());
    this->Message = "legacy VTK file '" + this->Path + "' (near byte " +
      std::to_string(at < 0 ? this->FileSize : at) + " of " + std::to_string(this->FileSize) +
      "): " + what;
    return this->Message;
  }

  /// The next word, lower case.
  bool Word(std::string& word)
  {
    if (!(this->File >> std::setw(256) >> word))
    {
      return false;
    }
    if (word.find('\0') != std::string::npos)
    {
      // VTK reads words as C strings, which end at the NUL: it would parse another file.
      this->NulByte = true;
      return false;
    }
    for (char& c : word)
    {
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return true;
  }

  /// The next word, which must be an integer in [low, high].
  bool Integer(long long& value, long long low, long long high)
  {
    std::string word;
    if (!this->Word(word))
    {
      return false;
    }
    char* end = nullptr;
    errno = 0;
    value = std::strtoll(word.c_str(), &end, 10);
    return errno == 0 && end && *end == '\0' && !word.empty() && value >= low && value <= high;
  }

  /// Bytes per value of a numeric legacy type; 0 for anything else.
  static double TypeSize(const std::string& type)
  {
    static const std::pair<const char*, double> types[] = { { "bit", 0.125 },
      { "unsigned_char", 1 }, { "signed_char", 1 }, { "char", 1 }, { "unsigned_short", 2 },
      { "short", 2 }, { "vtkidtype", 8 }, { "unsigned_int", 4 }, { "int", 4 },
      { "unsigned_long", 8 }, { "long", 8 }, { "vtktypeint64", 8 }, { "vtktypeuint64", 8 },
      { "float", 4 }, { "double", 8 } };
    for (const auto& known : types)
    {
      if (type == known.first)
      {
        return known.second;
      }
    }
    return 0.0;
  }

  /// Skips `count` values of `type` (binary: raw bytes after the end of the line; ASCII:
  /// words that are numbers), after checking them against the file's size.
  bool Values(long long count, const std::string& type, const std::string& what)
  {
    const double size = TypeSize(type);
    if (size <= 0.0)
    {
      this->Error(
        what + " have type '" + type + "'; expected a numeric type (float, double, int, ...)");
      return false;
    }
    this->File.clear();
    const long long at = static_cast<long long>(this->File.tellg());
    const double bytes = this->Binary ? std::ceil(size * count) : 2.0 * count - 1.0;
    if (count < 0 || at < 0 || bytes > static_cast<double>(this->FileSize - at) + 1.0)
    {
      this->Error(what + " claim " + std::to_string(count) +
        " values, more than the rest of the file holds");
      return false;
    }
    if (this->Binary)
    {
      std::string rest;
      std::getline(this->File, rest);
      this->File.seekg(static_cast<long long>(bytes), std::ios::cur);
      if (!this->File || static_cast<long long>(this->File.tellg()) > this->FileSize)
      {
        this->Error(what + " are truncated");
        return false;
      }
      return true;
    }
    std::string word;
    for (long long n = 0; n < count; ++n)
    {
      char* end = nullptr;
      if (!this->Word(word) || (std::strtod(word.c_str(), &end), !end || *end != '\0'))
      {
        this->Error(what + ": value " + std::to_string(n) + " of " + std::to_string(count) +
          (word.empty() ? std::string(" is missing") : " is '" + word + "', not a number"));
        return false;
      }
    }
    return true;
  }

  /// FIELD name arrays, then per array: name components tuples type, values.
  bool FieldData()
  {
    std::string name, arrayName, type;
    long long arrays = 0;
    if (!this->Word(name) || !this->Integer(arrays, 0, 1 << 20))
    {
      this->Error("FIELD needs a name and a number of arrays");
      return false;
    }
    this->Consumed(name, 1); // VTK's field data reader consumes the name
    
    for (long long a = 0; a < arrays; ++a)
    {
      long long components = 0, tuples = 0;
      if (!this->Word(arrayName))
      {
        this->Error("field data '" + name + "' ends before its array " + std::to_string(a));
        return false;
      }
      this->Consumed(arrayName, 0);
      if (arrayName == "null_array")
      {
        continue;
      }
      if (!this->Integer(components, 1, 1 << 20) || !this->Integer(tuples, 0, 1LL << 40) ||
        !this->Word(type))
      {
        this->Error("array '" + arrayName + "' of field data '" + name +
          "' needs a component count, a tuple count and a type");
        return false;
      }
      if (!this->Values(components * tuples, type, "the values of field array '" + arrayName + "'"))
      {
        return false;
      }
    }
    return true;
  }

  /// METADATA blocks (INFORMATION, COMPONENT_NAMES) end with an empty line.
  void SkipMetadata()
  {
    std::string line;
    std::getline(this->File, line);
    while (std::getline(this->File, line) && line.find_first_not_of(" \t\r") != std::string::npos)
    {
    }
  }

  /// One attribute of a POINT_DATA or CELL_DATA section, keyword already read.
  bool Attribute(const std::string& keyword)
  {
    std::string name, type, word;
    long long width = 0;
    if (keyword == "scalars")
    {
      long long components = 1;
      if (!this->Word(name) || !this->Word(type) || !this->Word(word))
      {
        this->Error("SCALARS needs a name, a type and LOOKUP_TABLE");
        return false;
      }
      if (word != "lookup_table")
      {
        char* end = nullptr;
        components = std::strtoll(word.c_str(), &end, 10);
        if (!end || *end != '\0' || components < 1 || components > 4 || !this->Word(word) ||
          word != "lookup_table")
        {
          this->Error("SCALARS '" + name + "' needs 1 to 4 components, then LOOKUP_TABLE");
          return false;
        }
      }
      if (!this->Word(word))
      {
        this->Error("SCALARS '" + name + "' needs a lookup table name");
        return false;
      }
      return this->Values(components * this->Tuples, type, "the values of '" + name + "'");
    }
    if (keyword == "vectors" || keyword == "normals" || keyword == "tensors" ||
      keyword == "tensors6" || keyword == "global_ids" || keyword == "pedigree_ids")
    {
      width = keyword == "tensors" ? 9
        : keyword == "tensors6"    ? 6
        : keyword == "global_ids" || keyword == "pedigree_ids" ? 1
                                   : 3;
      if (!this->Word(name) || !this->Word(type))
      {
        this->Error(keyword + " needs a name and a type");
        return false;
      }
      return this->Values(width * this->Tuples, type, "the values of '" + name + "'");
    }
    if (keyword == "texture_coordinates")
    {
      if (!this->Word(name) || !this->Integer(width, 1, 3) || !this->Word(type))
      {
        this->Error("TEXTURE_COORDINATES needs a name, 1 to 3 components and a type");
        return false;
      }
      return this->Values(width * this->Tuples, type, "the values of '" + name + "'");
    }
    if (keyword == "color_scalars" || keyword == "lookup_table")
    {
      long long entries = this->Tuples;
      if (!this->Word(name) || !this->Integer(width, 1, 1 << 20))
      {
        this->Error(keyword + " needs a name and a count");
        return false;
      }
      if (keyword == "lookup_table")
      {
        entries = width; // a table of `width` RGBA entries
        width = 4;
      }
      // Unsigned bytes in binary files, floats in ASCII.
      return this->Values(width * entries, this->Binary ? "unsigned_char" : "float",
        "the values of '" + name + "'");
    }
    this->Error("unexpected word '" + keyword + "' in the point or cell data");
    return false;
  }

  std::string Path;
  std::ifstream File;
  long long FileSize = 0;
  bool Binary = false;
  long long Tuples = 0;
  std::string Message;
  bool NulByte = false; // a word with a NUL byte was read
  std::vector<long long> FieldKeywords; // where the FIELD keywords accepted start
};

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
  const std::string checkError = LegacyScan(this->FileName).Run();
  if (!checkError.empty())
  {
    return this->Fail(checkError);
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
  const std::string sizeError = CheckPlot3DSizes(this->Plot3DGeometry, this->Plot3DSolution);
  if (!sizeError.empty())
  {
    return this->Fail(sizeError);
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
