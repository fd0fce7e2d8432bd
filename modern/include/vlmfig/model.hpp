// model.hpp - named model switches, one per quirk of the 1990 program.
//
// Every switch is named after the *corrected* behaviour; `false` reproduces
// TOO.FOR (NASA CR-185572, App. B). The `legacy` preset therefore has all
// switches false ("all quirks on"). The `reference` variant sets every
// implemented switch true except flap_rotation_exact (its flaps deflect by
// the linear model on the lattice built around them: model.cpp,
// docs/variants.md); it is the default of Case and of the TOML reader.
#pragma once

#include <span>
#include <string_view>

namespace vlmfig {

enum class Variant { legacy, reference };

// [model] leading_edge: what the leading edge does with its suction.
//   sharp: the flow separates at the edge and the suction becomes the
//          Polhamus vortex force, normal to the plate (the 1990 program's
//          only edge; the default).
//   round: the flow stays attached and the suction acts as thrust along
//          the chord: no vortex lift at any edge (CD = CDi_trefftz for a
//          flat wing).
enum class LeadingEdge { sharp, round };

struct Model {
  Variant variant = Variant::legacy;
  LeadingEdge leading_edge = LeadingEdge::sharp;

  // Q1. BIGSUB ILOC 3/4: exact mirror in the inclined ground plane instead of
  // z' = -z - R sin2a cos2a, x' = XSEC - R cos2a.
  bool exact_ground_image = false;
  // Q3/Q11. ZWAKEIN: trace each wake node from the (moved) node upstream instead of
  // displacing node k from its ORIGINAL flat position with the velocity at
  // node k-1.
  bool wake_traced_node_to_node = false;
  // Q4. BIOTVEC: close each trailing line with a semi-infinite leg after the
  // last wake node (the listing's wake ends at node NWAKE+1).
  bool wake_semi_infinite = false;
  // Q5. BIGSUB NEVEN=2: COSUM is zeroed at every bound-vortex call, so only the
  // last bound vortex (I=NSPAN, K=NCHORD) contributes to wake velocities.
  bool wake_velocity_all_bound_vortices = false;
  // Q8. TOO.FOR main loop: DELTD is set by CNDNS2 after the first assembly, so
  // the first solve uses undeflected normals in A (slopes only in the RHS).
  bool first_pass_deflected_normals = false;
  // Q9. FLAPTE: trailing-edge points are moved only when K == 5 (hard-coded),
  // i.e. never when NCHORD < 5.
  bool te_points_move_for_any_nchord = false;
  // Q7. PPITCH: potential moment arm taken at the control point (3/4 panel);
  // true: at the bound-vortex midpoint (1/4 panel).
  bool moment_arm_at_bound_vortex = false;
  // Q7. PPITCH: potential moment not divided by CBAR (VPITCH is).
  bool potential_moment_divided_by_chord = false;
  // Q12. FOUND: (CRAN(1)-CORE) .LT. 1e-7 is always true, so the first LE segment
  // is used for every y (chords, suction angle XWEE, ALOSS).
  bool leading_edge_cranks_used = false;
  // Q6. VORTEX: suction-analogy downwash WI taken at the trailing-edge nodes
  // from the phase-2 sums; true: the strip's leading-edge thrust is the
  // chordwise Kutta-Joukowski force on its bound vortices with the velocity
  // induced at their midpoints by every vortex and image (loads.hpp).
  bool suction_from_near_field_thrust = false;
  // Q2. SECDIS = h/sin a, Kp = sum/sin a, Kv = CLv/(sin^2 a cos a): alpha = 0
  // is a division by zero. true: ground plane without SECDIS; Kp and Kv at
  // alpha = 0 from the linearised (unit sin alpha) solution; alpha = 0 valid.
  bool zero_alpha_limits = false;
  // Q4 (flat part). The flat wake (and the start of the relaxation) lies in
  // the chord plane; true: along the free stream (parallel to the ground).
  bool flat_wake_along_freestream = false;
  // Q19. VORTEX/VPITCH: the vortex moment uses the vortex LIFT (Cs cos a) as
  // force; true: the vortex normal force Cs (as the potential moment uses
  // CN = CL/cos a, report eq. 2.31).
  bool vortex_moment_from_normal_force = false;
  // Q10. ZWAKEIN: sticky per-node flags, NODER tested only when NODEL
  // passed, the sum only when the last node passed; true: converged when
  // every node's angle in the same pass is below the tolerance.
  bool wake_convergence_all_nodes = false;
  // Issue 4 (not a quirk of the listing). Wake-node velocities from singular line vortices: a node
  // passing near another trailing line gets an unbounded velocity and the
  // relaxation does not converge; true: vortex-blob desingularisation of
  // the wake-node velocities (only those; the influence matrix is
  // unchanged), 1/d^2 -> 1/(d^2 + delta^2), delta = kWakeCoreRadius root
  // chords (kernels.hpp, docs/variants.md).
  bool wake_vortex_core = false;
  // Q16. PERPLE/PERPTE: flapped points only lowered by DISTN sin(delta)
  // cos(DI); true: rotated about the hinge line (lattice.hpp deflect_flaps),
  // slopes from the rotated surface.
  // With flaps_in_lattice the two choices are the two deflection models of
  // the fitted lattice (lattice.hpp deflect_fitted_flaps): true, `exact`, a
  // rigid facet rotated about the hinge, the wake leaving the deflected
  // trailing edge; false, `linear`, normals rotated and geometry in place
  // (AVL's); they differ by O(delta^2) in free air.
  bool flap_rotation_exact = false;
  // Q17. Dihedral only in the normals; true: also in the geometry,
  // z += |y| tan(DI) (lattice.hpp apply_dihedral), hence in the images and
  // the ground-height check.
  bool dihedral_in_geometry = false;
  // Q20. WLIFT/PPITCH (eq. 2.25): the potential normal force of a bound
  // vortex is Gamma cos(a) per unit span, the free stream only; the velocity
  // the wing, its wake and the ground images induce at the bound vortex is
  // lost (in ground effect the images slow the flow at the wing). true: one
  // Kutta-Joukowski force per bound vortex, F = Gamma (V_inf + v) x l at its
  // midpoint, v induced by every vortex and image (self excluded); N and T
  // from that one F (loads.hpp, docs/variants.md).
  bool potential_force_near_field = false;
  // Q22. VORTEX (eqs. 2.26-2.27): the suction-analogy force Gamma (sin a -
  // WI) / sin(XWEE) is positive at either sign of alpha (the 1990 program
  // ran alpha > 0 only): at negative alpha the vortex lift would still act
  // upward. true: the vortex force acts on the suction side, with the sign
  // of the leading-edge loading; CL, CM antisymmetric in alpha.
  bool vortex_lift_sign_follows_loading = false;
  // Q6 (second part). VORTEX: the suction is the strip's whole chordwise
  // force; with a deflected flap that counts the flap's pressure drag as
  // suction and turns it into vortex lift. true: the suction of the
  // leading-edge singularity alone, read from the strip's first chordwise
  // vortex (loads.hpp); overrides suction_from_near_field_thrust.
  bool suction_from_leading_edge_singularity = false;
  // Q23. BIGSUB/FACTOR: the Biot-Savart cut-offs are absolute lengths
  // (|r1 x r2| <= 1e-8, |r1| <= 1e-9 root chords), so a vortex of a panel
  // smaller than about 1e-4 root chords induces nothing at its own control
  // point (fine cosine lattices: the tip strips of a pointed delta), and
  // the matrix turns singular. true: scale-free cut-offs
  // (kernels.hpp kRelativeCutoffs), only points on a segment's line are cut.
  bool kernel_cutoffs_relative = false;
  // Not a quirk of the listing (it has no cosine lattice): the cosine
  // lattice's control points sit at the strip's y-midpoint, which near the
  // tip (strips O(1/N^2) wide) is O(1) of a strip away from the Glauert
  // midpoint y = s sin(pi/2 (i + 1/2)/N) that cosine spacing needs (the
  // semicircle rule); Kp converged to the uniform lattice's limit five
  // times more slowly. true: the Glauert midpoint. Also: the reference
  // factorises the row-equilibrated matrix (solver.hpp), so that rcond
  // measures the conditioning, not the ratio of the panel sizes.
  bool cosine_control_points_glauert = false;
  // Q24. VORTEX (eqs. 2.26-2.28): the suction is summed from the lattice's
  // local forces, so its total depends on the panel shape (70 deg delta:
  // Kv 3.43 on 5 x 80, 3.04 on 80 x 20). true: the total is Polhamus's own
  // far-field balance, C_T = (C_N sin a - CDi_trefftz) / cos a minus the
  // chordwise pressure force of the tilted (flap, camber) panels, spread
  // over the span as the strips' leading-edge suction distributes it
  // (suction.hpp).
  bool suction_total_from_far_field = false;
  // Q25. WLIFT/PPITCH: CL_p = C_N cos a drops the whole chordwise force and
  // CM_p has no chordwise-force moment. true: the chordwise pressure force
  // of tilted panels (a flap's pressure drag) stays in CL and CD, and every
  // force's moment about the reference point (x = CMOM, z = 0) is in CM,
  // including the chordwise forces' moment about the reference height
  // (dihedral, camber, flaps); only the edge suction is what the analogy
  // rotates (suction.hpp).
  bool chordwise_force_in_lift_and_moment = false;
  // Q26. VORTEX: only the leading edge has a vortex; a side edge (a tip with
  // chord: rectangles, cropped deltas) has none. true: Lamar's augmented
  // vortex lift (NASA TR R-428, TN D-7921): the side-edge suction is the
  // spanwise Kutta-Joukowski force on the tip chord's bound legs, turned
  // normal to the plate at the tip (CL_vortex_side, Kv_se; suction.hpp).
  bool side_edge_vortex_lift = false;
  // Q27. GEOM/FLAPLE/FLAPTE: the lattice ignores the flaps and FLAPTE/FLAPLE
  // deflect every point inside a flap's region, so a panel may straddle a
  // hinge (its control point on one side, its vortex on the other) and a
  // strip a side edge, and a point on a side edge, shared by two strips,
  // moves for both: the flap's area jumps by a strip as the lattice or the
  // hinge moves by round-off. true: the lattice is built around the flaps
  // (lattice.hpp build_fitted_lattice: a strip edge at every side edge, a
  // chordwise lattice line on every hinge, the trailing legs bent at the
  // hinge), a panel is on a flap or not by construction.
  bool flaps_in_lattice = false;
};

Model model_preset(Variant v) noexcept;

// Table of switches for the reader, docs and writers.
struct ModelSwitch {
  std::string_view key;
  bool Model::*member;
  std::string_view description;
  bool implemented_when_true;
};
std::span<const ModelSwitch> model_switches() noexcept;

std::string_view to_string(Variant v) noexcept;
std::string_view to_string(LeadingEdge e) noexcept;

}  // namespace vlmfig
