// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// The strict scan of legacy .vtk structured grid files (see the header).
#include "vtkCurvilinearLegacyCheck.h"

#include "vtkCurvilinearSystem.h"

#include <algorithm>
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

namespace
{
/// The scan of one file, keyword by keyword, keeping where each problem is.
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
        const long long limit = vtkCurvilinearSystem::GetMemoryLimit();
        const long long d[3] = { extent ? e[1] - e[0] + 1 : e[0], extent ? e[3] - e[2] + 1 : e[1],
          extent ? e[5] - e[4] + 1 : e[2] };
        if (d[0] < 1 || d[1] < 1 || d[2] < 1 ||
          12.0 * d[0] * d[1] * d[2] > static_cast<double>(limit))
        {
          return this->Error("the dimensions " + std::to_string(d[0]) + " x " +
            std::to_string(d[1]) + " x " + std::to_string(d[2]) +
            " are not positive or give more points than this process may allocate (" +
            vtkCurvilinearSystem::FormatBytes(limit) + ")");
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
      this->Error(
        what + " claim " + std::to_string(count) + " values, more than the rest of the file holds");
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
      width = keyword == "tensors"                             ? 9
        : keyword == "tensors6"                                ? 6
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
      return this->Values(
        width * entries, this->Binary ? "unsigned_char" : "float", "the values of '" + name + "'");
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
  bool NulByte = false;                 // a word with a NUL byte was read
  std::vector<long long> FieldKeywords; // where the FIELD keywords accepted start
};
} // namespace

//------------------------------------------------------------------------------
std::string vtkCurvilinearLegacyCheck::CheckFile(const std::string& path)
{
  return LegacyScan(path).Run();
}
