#pragma once
// The wall velocity that puts no slip on the wet face (numerics.wall_velocity
// = WALL_VELOCITY_MIRRORED).
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

// A wall particle carrying its wall's velocity v_w holds the fluid still at
// its own centre, half a spacing and more behind the wet face, so a fluid
// sliding along the wall feels the no-slip condition too far away. Adami,
// Hu and Adams (2012, eq. 22-23) give each wall particle instead the mirror
// of the fluid beside it, 2 v_w - <u_f>, with <u_f> the kernel-weighted
// (Shepard) average over its fluid neighbours: the velocity then crosses v_w
// between the fluid and the wall, on the wet face. `out` is `u` with every
// wall particle that has a fluid neighbour so mirrored; fluid particles,
// dummies (no neighbour row: their prescribed velocity) and dry wall
// particles keep their value.
template <int Dim>
void mirrored_wall_velocity(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                            const std::vector<Vec<Dim>>& u, std::vector<Vec<Dim>>& out);

}  // namespace smps
