#pragma once
// The warnings of a run: counted in the summary, the first 50 kept for summary.json, the
// first 20 printed (unless quiet).
#include <cstdio>
#include <string>

#include "scenario/run_summary.h"

namespace vw::scenario {

class RunWarnings {
 public:
  RunWarnings(bool quiet, RunSummary& summary) : quiet_(quiet), summary_(&summary) {}
  void add(const std::string& message) {
    ++summary_->warnings;
    if (summary_->warning_messages.size() < 50) summary_->warning_messages.push_back(message);
    if (!quiet_ && summary_->warnings <= 20)
      std::fprintf(stderr, "vwsim: warning: %s\n", message.c_str());
  }

 private:
  bool quiet_;
  RunSummary* summary_;
};

}  // namespace vw::scenario
