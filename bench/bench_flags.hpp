// The benchmarks' own --NAME=VALUE flags, beside Google Benchmark's.
#pragma once

#include <benchmark/benchmark.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace clusterlab::bench {

struct Flag
{
  std::string  prefix;  // "--name="
  std::string* value;
};

// Takes our flags out of argv into their values and gives every other
// argument to Google Benchmark. Returns false when an argument is neither
// ours nor its (it has then said which).
inline bool parseFlags(int argc, char** argv, std::initializer_list<Flag> flags)
{
  std::vector<char*> rest{argv[0]};
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg  = argv[i];
    bool              ours = false;
    for(const Flag& flag : flags)
      if(arg.rfind(flag.prefix, 0) == 0)
      {
        *flag.value = arg.substr(flag.prefix.size());
        ours        = true;
        break;
      }
    if(!ours)
      rest.push_back(argv[i]);
  }
  int count = int(rest.size());
  benchmark::Initialize(&count, rest.data());
  return !benchmark::ReportUnrecognizedArguments(count, rest.data());
}

}  // namespace clusterlab::bench
