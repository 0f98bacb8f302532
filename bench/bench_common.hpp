#pragma once
// What every benchmark records beside its figures: the machine and the run.
#include <fstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

namespace hopf::bench {

inline nlohmann::json machine() {
  std::string model = "unknown";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return {{"nproc", std::thread::hardware_concurrency()}, {"cpu_model", model}};
}

}  // namespace hopf::bench
