// The functional chip as the driver's bus: platform::FunctionalMmio under the name the render
// code and the tests have used.
#pragma once

#include "platform/functional_board.h"

namespace rg1::render {

using FunctionalBus = platform::FunctionalMmio;

}  // namespace rg1::render
