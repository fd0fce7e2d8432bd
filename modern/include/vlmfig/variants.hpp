// variants.hpp - the effect of each correction of the reference variant.
//
// docs/variants.md embeds the output of variant_effect_table() between the
// markers kVariantTableBegin / kVariantTableEnd; a unit test fails when the
// two differ (regenerate with the CLI, or paste the function's output).
#pragma once

#include <string>
#include <string_view>

namespace vlmfig {

inline constexpr std::string_view kVariantTableBegin = "<!-- BEGIN variant_effect_table (generated) -->";
inline constexpr std::string_view kVariantTableEnd = "<!-- END variant_effect_table -->";

// Markdown table: CL, CM, Kp, Kv of the reference variant and of the
// reference with each implemented switch alone set back to the 1990
// behaviour, on three cases: the listed 1990 case (70 deg delta, h/b 0.1,
// alpha 24 deg, TE flap 8.5 deg, 5 x 4, relaxed wake), and the 70 deg delta
// in free air at alpha 10 and 24 deg (5 x 4, relaxed). Deterministic.
std::string variant_effect_table();

inline constexpr std::string_view kWakeSensitivityBegin = "<!-- BEGIN wake_sensitivity_table (generated) -->";
inline constexpr std::string_view kWakeSensitivityEnd = "<!-- END wake_sensitivity_table -->";

// Markdown table: sensitivity of the reference relaxed wake's ground effect
// on the 70 deg delta (20 x 20 cosine, alpha 20 deg, h/b 0.1 and free air)
// to the vortex-core radius, the node spacing and the wake length: CL_p
// ratio h/b 0.1 to free air, CL, CM, iterations, convergence, residual and
// the nodes the ground safeguard held. Deterministic; about 20 relaxed
// solves.
std::string wake_sensitivity_table();

}  // namespace vlmfig
