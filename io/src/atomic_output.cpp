#include "mesofrac/io/atomic_output.hpp"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace mesofrac::io {

AtomicOutput::AtomicOutput(std::vector<std::string> finalNames) : final_(std::move(finalNames)) {
  const std::string suffix = ".partial." + std::to_string(static_cast<long>(::getpid()));
  for (const auto& name : final_) temporary_.push_back(name + suffix);
}

AtomicOutput::~AtomicOutput() {
  if (!committed_)
    for (const auto& name : temporary_) std::remove(name.c_str());
}

void AtomicOutput::commit() {
  for (std::size_t i = 0; i < final_.size(); ++i)
    if (std::rename(temporary_[i].c_str(), final_[i].c_str()) != 0)
      throw std::runtime_error("cannot move '" + temporary_[i] + "' to '" + final_[i] + "'");
  committed_ = true;
}

}  // namespace mesofrac::io
