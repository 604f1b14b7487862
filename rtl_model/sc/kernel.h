// The SystemC kernel elaborates and runs once per simulation context, but a process may want
// several approx runs (tests, sweeps). fresh_kernel() gives the next run a context of its own.
#pragma once

namespace rg1::sc {

// Call before building a run's modules. The previous context is left behind, not destroyed:
// SystemC offers no supported way to tear one down, and its threads' stacks are small.
void fresh_kernel();

}  // namespace rg1::sc
