#pragma once
// One probe run: build a participant (secure or not), try the requested readers and writers, write
// marked samples, watch matching and reception for a while, report.

#include "probe_options.hpp"
#include "probe_report.hpp"

#include <atomic>
#include <memory>

namespace shoal::probe {

class ProbeRun {
 public:
  ProbeRun(const ProbeOptions& options, const std::atomic<bool>& stop);
  /// Deletes the participants (this can hang in Fast DDS 2.9.1: see main.cpp's watchdog).
  ~ProbeRun();
  ProbeRun(const ProbeRun&) = delete;
  ProbeRun& operator=(const ProbeRun&) = delete;

  /// Runs until options.duration has passed, the stop condition holds, or `stop` becomes true.
  /// Never throws for DDS refusals: those are results, reported in the ProbeReport. The
  /// participants live on until the destructor, so the report can be printed first.
  ProbeReport run();

 private:
  struct Sessions;
  const ProbeOptions& options_;
  const std::atomic<bool>& stop_;
  std::unique_ptr<Sessions> sessions_;
};

}  // namespace shoal::probe
