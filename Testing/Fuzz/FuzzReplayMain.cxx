// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
// main() for builds without libFuzzer: runs each file named on the command line, or every
// file in each folder named, through LLVMFuzzerTestOneInput once. The seed corpora and the
// regression inputs thereby become ordinary tests of any build (gcc, ASan, TSan, Valgrind).
// Like libFuzzer's -timeout, an input still running after CURVILINEAR_FUZZ_TIMEOUT seconds
// (default 60) is a hang: SIGALRM ends the process.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int a = 1; a < argc; ++a)
  {
    const fs::path path(argv[a]);
    if (fs::is_directory(path))
    {
      for (const auto& entry : fs::directory_iterator(path))
      {
        if (entry.is_regular_file())
        {
          inputs.push_back(entry.path());
        }
      }
    }
    else if (fs::is_regular_file(path))
    {
      inputs.push_back(path);
    }
    else
    {
      std::cerr << "no such file or folder: " << path << "\n";
      return 1;
    }
  }
  std::sort(inputs.begin(), inputs.end());
  const char* timeout = std::getenv("CURVILINEAR_FUZZ_TIMEOUT");
  const unsigned seconds = timeout ? static_cast<unsigned>(std::atoi(timeout)) : 60u;
  for (const fs::path& input : inputs)
  {
    std::cout << "running " << input.string() << std::endl;
    std::ifstream file(input, std::ios::binary);
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    alarm(seconds);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    alarm(0);
  }
  std::cout << inputs.size() << " inputs ran without a failure" << std::endl;
  return 0;
}
