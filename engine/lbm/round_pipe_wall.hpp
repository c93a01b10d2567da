// The wall of the 3D lattice's cross-section on the Cartesian lattice
// (docs/method.md section 9): the round pipe's circle, or the four flat walls
// of a square duct (the settling box's sides); which cross-section cells are
// fluid, and for every fluid cell the links that cross the wall, with the
// fraction q of the link on the fluid side, for interpolated bounce-back
// (Bouzidi, Firdaouss & Lallemand 2001; q = 1/2 is half-way bounce-back).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/lbm/d3q19.hpp"

namespace pf::lbm {

enum class CrossSectionShape { kCircle, kSquare };

// The cross-section of an n x n lattice (y, z): the pipe axis runs along x
// through (n/2, n/2); cell (j, k) has its centre at (j + 1/2, k + 1/2).
struct PipeCrossSection {
  int n = 0;            // cells along y and along z
  double radius = 0;    // R in lattice units; kSquare: the half-width
  double centre = 0;    // n / 2
  CrossSectionShape shape = CrossSectionShape::kCircle;

  bool is_fluid(int j, int k) const;
  // Distance of the centre of (j, k) from the axis.
  double radial_distance(int j, int k) const;
  // The fraction q in (0, 1] of the link from the centre of fluid cell (j, k)
  // along (cy, cz) that lies inside the wall, for a link that ends outside.
  double link_fraction(int j, int k, int cy, int cz) const;
};

// The cross-section for a pipe of diameter D (lattice units): n = ceil(D) + 2,
// so that one layer of solid cells surrounds the circle on every side and every
// fluid cell's neighbours exist.
PipeCrossSection round_pipe_cross_section(double diameter);

// A square duct of `cells` fluid cells across, inside one layer of solid cells
// (n = cells + 2): its walls lie half-way between the outer fluid cells and the
// solid ones, so that every link crosses them at q = 1/2 and the interpolated
// rule is half-way bounce-back, exact for a flat wall midway between nodes.
PipeCrossSection square_duct_cross_section(int cells);

// One link from fluid cell (j, k) in direction `outgoing` that ends inside the
// wall: the wall crosses it at the fraction q in (0, 1] of its length.
struct WallLink {
  int j = 0, k = 0;
  int outgoing = 0;  // D3Q19 direction from the fluid cell towards the wall
  double q = 0;
};

// Every such link of every fluid cell, ordered by (k, j, direction).
std::vector<WallLink> wall_links(const PipeCrossSection& section);

}  // namespace pf::lbm
