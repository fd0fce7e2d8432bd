// model.cpp - switch table and presets.
#include "vlmfig/model.hpp"

#include <array>

namespace vlmfig {

namespace {
constexpr std::array kSwitches{
    ModelSwitch{"exact_ground_image", &Model::exact_ground_image,
                "exact mirror in the inclined ground plane (legacy: z' = -z - R sin2a cos2a)", true},
    ModelSwitch{"wake_traced_node_to_node", &Model::wake_traced_node_to_node,
                "trace wake nodes from the moved node upstream (legacy: displace node k from its flat "
                "position with the velocity at node k-1)",
                true},
    ModelSwitch{"wake_semi_infinite", &Model::wake_semi_infinite,
                "close each trailing line with a semi-infinite leg (legacy: finite wake)", true},
    ModelSwitch{"wake_velocity_all_bound_vortices", &Model::wake_velocity_all_bound_vortices,
                "all bound vortices induce wake velocities (legacy: only the last one)", true},
    ModelSwitch{"first_pass_deflected_normals", &Model::first_pass_deflected_normals,
                "first solve uses deflected normals (legacy: undeflected in A)", true},
    ModelSwitch{"te_points_move_for_any_nchord", &Model::te_points_move_for_any_nchord,
                "flapped trailing-edge points move for any chordwise count (legacy: only K == 5)",
                true},
    ModelSwitch{"moment_arm_at_bound_vortex", &Model::moment_arm_at_bound_vortex,
                "potential moment arm at the bound-vortex midpoint (legacy: control point)", true},
    ModelSwitch{"potential_moment_divided_by_chord", &Model::potential_moment_divided_by_chord,
                "divide the potential moment by the reference chord (legacy: not divided)", true},
    ModelSwitch{"leading_edge_cranks_used", &Model::leading_edge_cranks_used,
                "local LE position/angle honour the LE cranks (legacy: first segment everywhere)",
                true},
    ModelSwitch{"suction_from_near_field_thrust", &Model::suction_from_near_field_thrust,
                "suction-analogy thrust from the Kutta-Joukowski force on each bound vortex, velocity from all "
                "vortices and images (legacy: downwash at the trailing-edge nodes, last bound vortex only)",
                true},
    ModelSwitch{"zero_alpha_limits", &Model::zero_alpha_limits,
                "finite at alpha = 0: ground plane without h/sin a, Kp and Kv as limits (legacy: divides "
                "by sin alpha)",
                true},
    ModelSwitch{"flat_wake_along_freestream", &Model::flat_wake_along_freestream,
                "flat (and initial) wake along the free stream (legacy: in the chord plane)", true},
    ModelSwitch{"vortex_moment_from_normal_force", &Model::vortex_moment_from_normal_force,
                "vortex moment from the vortex normal force Cs (legacy: from the vortex lift Cs cos a)",
                true},
    ModelSwitch{"wake_convergence_all_nodes", &Model::wake_convergence_all_nodes,
                "wake converged when all node angles of one pass are below tolerance (legacy: sticky flags)",
                true},
    ModelSwitch{"wake_vortex_core", &Model::wake_vortex_core,
                "wake-node velocities with a vortex core of 0.05 root chords (legacy: singular line "
                "vortices)",
                true},
    ModelSwitch{"flap_rotation_exact", &Model::flap_rotation_exact,
                "rotate flapped points about the hinge line, slopes from the rotated surface (legacy: "
                "lowered only)",
                true},
    ModelSwitch{"dihedral_in_geometry", &Model::dihedral_in_geometry,
                "dihedral in the lattice geometry, z += |y| tan(DI) (legacy: normals only)", true},
    ModelSwitch{"potential_force_near_field", &Model::potential_force_near_field,
                "one Kutta-Joukowski force per bound vortex, F = Gamma (V_inf + v) x l with the velocity v of "
                "every vortex and image; normal and chordwise force from it (legacy: free stream only, eq. 2.25)",
                true},
    ModelSwitch{"vortex_lift_sign_follows_loading", &Model::vortex_lift_sign_follows_loading,
                "vortex force on the suction side, with the sign of the leading-edge loading: antisymmetric in "
                "alpha (legacy: vortex lift positive at either sign of alpha)",
                true},
    ModelSwitch{"kernel_cutoffs_relative", &Model::kernel_cutoffs_relative,
                "Biot-Savart cut-offs relative to the segment (legacy: absolute 1e-8 root chords, which cut the "
                "influence of panels smaller than about 1e-4 root chords)",
                true},
    ModelSwitch{"cosine_control_points_glauert", &Model::cosine_control_points_glauert,
                "cosine lattice: control points at the strips' Glauert-angle midpoints (before: y-midpoints, "
                "O(1) of a strip off near the tip)",
                true},
    ModelSwitch{"flaps_in_lattice", &Model::flaps_in_lattice,
                "the lattice is built around the flaps: a strip edge at every side edge, a chordwise lattice line on "
                "every hinge (legacy: flapped points found by region tests on the listing's lattice)",
                true},
    ModelSwitch{"suction_from_leading_edge_singularity", &Model::suction_from_leading_edge_singularity,
                "suction from the leading-edge singularity, read from the first chordwise vortex of each strip "
                "(legacy: the strip's whole chordwise force)",
                true},
    ModelSwitch{"suction_total_from_far_field", &Model::suction_total_from_far_field,
                "suction total from the far field, C_T = (C_N sin a - CDi_trefftz)/cos a less the tilted panels' "
                "chordwise pressure force, spread as the leading-edge suction (legacy: summed from the lattice's "
                "local forces, which depends on the panel shape)",
                true},
    ModelSwitch{"chordwise_force_in_lift_and_moment", &Model::chordwise_force_in_lift_and_moment,
                "the chordwise force that is not edge suction stays in CL and CD, and every force's moment, the "
                "chordwise ones' about the reference height too, is in CM (legacy: CL_p = C_N cos a, no "
                "chordwise moment)",
                true},
    ModelSwitch{"side_edge_vortex_lift", &Model::side_edge_vortex_lift,
                "Lamar's side-edge vortex lift from the tip chord's bound-leg forces (legacy: leading edge only)",
                true},
};
}  // namespace

Model model_preset(Variant v) noexcept {
  Model m;
  m.variant = v;
  if (v == Variant::reference) {
    for (const auto& s : kSwitches)
      if (s.implemented_when_true) m.*(s.member) = true;
    // The reference deflects its flaps by the linear model (normals
    // rotated, geometry in place, AVL's) on the lattice built around them:
    // it converges on every flap the tests check; the exact rotation does
    // for full-span flaps, but a part-span flap's sealed side edges cost it
    // about half an edge strip (docs/variants.md, issue 22).
    m.flap_rotation_exact = false;
  }
  return m;
}

std::span<const ModelSwitch> model_switches() noexcept { return kSwitches; }

std::string_view to_string(Variant v) noexcept {
  return v == Variant::legacy ? "legacy" : "reference";
}

std::string_view to_string(LeadingEdge e) noexcept { return e == LeadingEdge::sharp ? "sharp" : "round"; }

}  // namespace vlmfig
