#pragma once
// Ending a process that left Fast DDS participants behind (a rejoin, or a
// secure agent that never got a view): deleting them can deadlock inside Fast
// DDS 2.9.1, and its factory would delete them in a static destructor.

namespace shoal::dds {

/// Flushes every log and ends the process with `code` at once (std::_Exit: no
/// static destructors). The loggers stay registered until the end: the
/// participants left behind still run their threads, and their discovery
/// listener logs. (With spdlog::shutdown() first, such a late log line found no
/// default logger and the agent died of SIGSEGV after a successful run.)
[[noreturn]] void exit_without_teardown(int code);

}  // namespace shoal::dds
