// Build-time switches that compile a feature out of the functional chip. The product build has
// every feature (all true); the feature-off benchmark (sim/bench/feature_off.cpp,
// docs/benchmarks.md) builds the cores once more per feature with RG1_WITHOUT_<FEATURE> defined,
// so that "feature off at run time" can be timed against "feature not there at all" on the same
// scene. Each switch guards only the run-time tests of its feature's state: with the feature off
// in the state, both builds compute the same thing.
#pragma once

namespace rg1::core {

#ifdef RG1_WITHOUT_FOG
inline constexpr bool kBuildFog = false;
#else
inline constexpr bool kBuildFog = true;
#endif
#ifdef RG1_WITHOUT_AA
inline constexpr bool kBuildAa = false;
#else
inline constexpr bool kBuildAa = true;
#endif
#ifdef RG1_WITHOUT_LIGHTING
inline constexpr bool kBuildLighting = false;
#else
inline constexpr bool kBuildLighting = true;
#endif
#ifdef RG1_WITHOUT_SPECULAR
inline constexpr bool kBuildSpecular = false;
#else
inline constexpr bool kBuildSpecular = true;
#endif

}  // namespace rg1::core
