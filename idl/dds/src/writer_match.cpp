#include "shoal/dds/writer_match.hpp"

#include <thread>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>

namespace shoal::dds {

bool wait_for_reader(eprosima::fastdds::dds::DataWriter& writer, std::chrono::milliseconds limit) {
  eprosima::fastdds::dds::PublicationMatchedStatus matched;
  const auto give_up = std::chrono::steady_clock::now() + limit;
  while (writer.get_publication_matched_status(matched) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
         matched.total_count == 0 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return matched.total_count > 0;
}

}  // namespace shoal::dds
