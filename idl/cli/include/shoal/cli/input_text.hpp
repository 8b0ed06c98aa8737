#pragma once
// Moved to the contract (shoal/contract/input_text.hpp) so that the libraries
// need no command-line helper; kept for the scenario loader, which still
// names this path.
#include "shoal/contract/input_text.hpp"
