#include "shoal/dds/exit_without_teardown.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include <spdlog/spdlog.h>

namespace shoal::dds {

void exit_without_teardown(int code) {
  spdlog::apply_all([](const std::shared_ptr<spdlog::logger>& logger) { logger->flush(); });
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace shoal::dds
