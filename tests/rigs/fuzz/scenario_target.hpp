#pragma once
// Fuzz targets of the file loaders. Any text must either load into a valid
// value or be refused with the loader's own error; properties checked (a
// violation aborts with a message):
//   scenario: ScenarioError reads "fuzz.yaml:LINE: FIELD: REASON"; no other
//     exception escapes; an accepted scenario has a positive finite arena,
//     dt, sizes and speeds, unique ascending robot ids, every robot inside
//     the arena and outside every obstacle, every threat inside the arena,
//     and a World built from it senses and steps without fault.
//   params: ParamsError is the only exception; accepted parameters pass
//     validate() again and their canonical YAML loads back to the same digest.

#include <cstddef>
#include <cstdint>

namespace shoal::fuzz {

int scenario_target(const std::uint8_t* data, std::size_t size);
int params_target(const std::uint8_t* data, std::size_t size);

}  // namespace shoal::fuzz
