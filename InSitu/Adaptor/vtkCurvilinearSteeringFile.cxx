// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// Steering file: process 0 reads, everyone parses the same text (see the header). No
// Catalyst and no rendering here, so it is testable on its own.
#include "vtkCurvilinearSteeringFile.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <fstream>
#include <sstream>

vtkStandardNewMacro(vtkCurvilinearSteeringFile);
vtkCxxSetObjectMacro(vtkCurvilinearSteeringFile, Controller, vtkMultiProcessController);

//------------------------------------------------------------------------------
vtkCurvilinearSteeringFile::vtkCurvilinearSteeringFile() = default;

//------------------------------------------------------------------------------
vtkCurvilinearSteeringFile::~vtkCurvilinearSteeringFile()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
std::string vtkCurvilinearSteeringFile::ReadShared() const
{
  std::string text;
  const bool reader = !this->Controller || this->Controller->GetLocalProcessId() == 0;
  if (reader)
  {
    for (const std::string* name : { &this->FileName, &this->OverlayFileName })
    {
      if (!name->empty())
      {
        std::ifstream file(*name);
        std::ostringstream content;
        content << file.rdbuf();
        // A newline between the two, so that a first file without a final one cannot
        // join its last line to the overlay's first.
        text += content.str() + "\n";
      }
    }
  }
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1)
  {
    long long size = static_cast<long long>(text.size());
    this->Controller->Broadcast(&size, 1, 0);
    text.resize(static_cast<std::size_t>(size));
    if (size > 0)
    {
      this->Controller->Broadcast(&text[0], static_cast<vtkIdType>(size), 0);
    }
  }
  return text;
}

//------------------------------------------------------------------------------
bool vtkCurvilinearSteeringFile::Update()
{
  std::string text = this->ReadShared();
  if (this->EverRead && text == this->Text)
  {
    return false;
  }
  this->EverRead = true;
  this->Text.swap(text);
  const std::map<std::string, std::vector<double>> before = this->Entries;
  this->Parse(this->Text);
  this->FindChanges(before);
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkCurvilinearSteeringFile::Parse(const std::string& text)
{
  this->Entries.clear();
  this->LastProblem.clear();
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line))
  {
    ++number;
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos)
    {
      continue;
    }
    const std::size_t equals = line.find('=');
    std::istringstream name(line.substr(0, equals));
    std::string key, extra;
    name >> key;
    std::vector<double> values;
    bool good = equals != std::string::npos && !key.empty() && !(name >> extra);
    if (good)
    {
      std::istringstream numbers(line.substr(equals + 1));
      std::string word;
      while (good && numbers >> word)
      {
        std::size_t used = 0;
        try
        {
          values.push_back(std::stod(word, &used));
        }
        catch (const std::exception&)
        {
          used = 0;
        }
        good = used == word.size();
      }
      good = good && !values.empty();
    }
    if (good)
    {
      this->Entries[key] = values;
    }
    else
    {
      this->LastProblem += this->FileName + ":" + std::to_string(number) +
        ": expected 'name = number [number ...]', got '" + line + "'\n";
    }
  }
}

//------------------------------------------------------------------------------
void vtkCurvilinearSteeringFile::FindChanges(
  const std::map<std::string, std::vector<double>>& before)
{
  this->ChangedNames.clear();
  for (const auto& entry : this->Entries)
  {
    auto old = before.find(entry.first);
    if (old == before.end() || old->second != entry.second)
    {
      this->ChangedNames.push_back(entry.first);
    }
  }
  for (const auto& entry : before)
  {
    if (!this->Entries.count(entry.first))
    {
      this->ChangedNames.push_back(entry.first);
    }
  }
}

//------------------------------------------------------------------------------
bool vtkCurvilinearSteeringFile::GetValues(
  const std::string& name, std::vector<double>& values) const
{
  auto entry = this->Entries.find(name);
  if (entry == this->Entries.end())
  {
    return false;
  }
  values = entry->second;
  return true;
}

//------------------------------------------------------------------------------
double vtkCurvilinearSteeringFile::GetValue(const std::string& name, double fallback) const
{
  auto entry = this->Entries.find(name);
  return entry == this->Entries.end() ? fallback : entry->second.front();
}

//------------------------------------------------------------------------------
std::vector<std::string> vtkCurvilinearSteeringFile::GetNames() const
{
  std::vector<std::string> names;
  for (const auto& entry : this->Entries)
  {
    names.push_back(entry.first);
  }
  return names;
}

//------------------------------------------------------------------------------
void vtkCurvilinearSteeringFile::AddTo(vtkFieldData* data) const
{
  for (const auto& entry : this->Entries)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(entry.first.c_str());
    array->SetNumberOfValues(static_cast<vtkIdType>(entry.second.size()));
    for (std::size_t n = 0; n < entry.second.size(); ++n)
    {
      array->SetValue(static_cast<vtkIdType>(n), entry.second[n]);
    }
    data->AddArray(array);
  }
}

//------------------------------------------------------------------------------
void vtkCurvilinearSteeringFile::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "OverlayFileName: " << this->OverlayFileName << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "EverRead: " << this->EverRead << "\n";
  os << indent << "Text: " << this->Text.size() << " characters\n";
  os << indent << "Entries: " << this->Entries.size() << "\n";
  for (const auto& entry : this->Entries)
  {
    os << indent.GetNextIndent() << entry.first << " =";
    for (double value : entry.second)
    {
      os << " " << value;
    }
    os << "\n";
  }
  os << indent << "LastProblem: " << this->LastProblem << "\n";
}
