#pragma once
// Waiting for a reader before leaving. DataWriter::wait_for_acknowledgments
// succeeds at once when no reader is matched, so a process that wrote samples
// a late reader should get (the observer's debug readers appear only once the
// run's RunInfo names the robots) must first wait for the match itself.

#include <chrono>

#include <fastdds/dds/publisher/DataWriter.hpp>

namespace shoal::dds {

/// Waits, at most `limit`, until `writer` has matched a reader.
/// @return whether one matched
bool wait_for_reader(eprosima::fastdds::dds::DataWriter& writer, std::chrono::milliseconds limit);

}  // namespace shoal::dds
