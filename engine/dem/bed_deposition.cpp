// Rain-and-roll deposition of a bed (see bed_deposition.hpp).
#include "engine/dem/bed_deposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "engine/dem/support_network.hpp"

namespace pf::dem {

namespace {

// A disk's path ends at a support only if it gets there within this many roll events; real
// piles need a handful, so hitting it means a degenerate geometry, not a slow bed.
constexpr int kMaxRollEvents = 10000;
// Relative slack of a contact: path events closer than this to the current position are the
// contact the disk already has.
constexpr double kContactSlack = 1e-9;
// Drops of one disk before it is kept where it would tip a disk below (see deposit_bed).
constexpr int kRedrawsForANetworkFit = 100;

struct Resting {
  Eigen::Vector2d centre;
  int support = -1;  // the disk it rolls on; -1: it rests (floor, or cradled)
  // At rest in a cradle of two disks: their indices and the contact normals into it.
  int cradle[2] = {-1, -1};
  Eigen::Vector2d cradle_normal[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  bool on_floor = false;
};

// Disks already placed, bucketed by x columns at least one largest diameter wide, so that a
// falling disk only looks at the columns within its reach.
class ColumnGrid {
 public:
  ColumnGrid(const Domain& domain, double largest_diameter_m)
      : domain_(domain),
        columns_(std::max(1, static_cast<int>(domain.length_m / largest_diameter_m))),
        width_m_(domain.length_m / columns_),
        members_(columns_) {}

  void add(int index, double x_m) { members_[column(x_m)].push_back(index); }

  // Every placed disk whose centre lies within reach_m of x along the pipe.
  template <class Visit>
  void for_each_near(double x_m, double reach_m, Visit visit) const {
    const int span = static_cast<int>(std::ceil(reach_m / width_m_));
    const int centre = column(x_m);
    const int first = domain_.periodic_x ? centre - span : std::max(0, centre - span);
    const int last = domain_.periodic_x ? centre + span : std::min(columns_ - 1, centre + span);
    if (domain_.periodic_x && last - first + 1 >= columns_) {
      for (const auto& members : members_)
        for (const int j : members) visit(j);
      return;
    }
    for (int c = first; c <= last; ++c) {
      for (const int j : members_[(c % columns_ + columns_) % columns_]) visit(j);
    }
  }

 private:
  int column(double x_m) const {
    return std::clamp(static_cast<int>(wrap_x(x_m, domain_.length_m) / width_m_), 0, columns_ - 1);
  }

  Domain domain_;
  int columns_;
  double width_m_;
  std::vector<std::vector<int>> members_;
};

class Depositor {
 public:
  Depositor(const Domain& domain, double largest_diameter_m)
      : domain_(domain), grid_(domain, largest_diameter_m), largest_radius_m_(0.5 * largest_diameter_m) {}

  // Where a disk of this radius dropped at x comes to rest, and what holds it there.
  Resting rest_position(double x_m, double radius_m, std::mt19937_64& rng) {
    Resting state = drop({x_m, std::numeric_limits<double>::infinity()}, radius_m, -1);
    for (int event = 0; state.support >= 0; ++event) {
      if (event == kMaxRollEvents) {
        std::ostringstream message;
        message << "deposit_bed: a disk of radius " << radius_m << " m dropped at x = " << x_m
                << " m found no rest after " << kMaxRollEvents << " roll events";
        throw std::runtime_error(message.str());
      }
      state = roll(state, radius_m, rng);
    }
    return state;
  }

  // Whether a disk there would overlap a placed one by more than the contact slack: the
  // rolling's path events are exact to round-off, but a rare degenerate path (a roll that
  // starts in a contact and runs into that disk) is caught here rather than kept.
  bool overlaps_placed(const Eigen::Vector2d& centre, double radius_m) const {
    bool overlaps = false;
    grid_.for_each_near(centre.x(), radius_m + largest_radius_m_, [&](int j) {
      const Disk& d = placed_[j];
      const double reach = radius_m + d.radius_m;
      const Eigen::Vector2d gap(dx(d.position_m.x(), centre.x()), centre.y() - d.position_m.y());
      if (gap.norm() < reach * (1.0 - 1e3 * kContactSlack)) overlaps = true;
    });
    return overlaps;
  }

  void add(const Disk& disk) {
    grid_.add(static_cast<int>(placed_.size()), disk.position_m.x());
    placed_.push_back(disk);
  }

  const std::vector<Disk>& placed() const { return placed_; }

 private:
  double dx(double from_m, double to_m) const {
    const double d = to_m - from_m;
    return domain_.periodic_x ? minimum_image(d, domain_.length_m) : d;
  }

  // Straight down from `from` until the floor or the first disk below (other than `ignore`).
  Resting drop(Eigen::Vector2d from, double r, int ignore) const {
    Resting best{{from.x(), r}, -1};
    best.on_floor = true;
    grid_.for_each_near(from.x(), r + largest_radius_m_, [&](int j) {
      if (j == ignore) return;
      const Disk& d = placed_[j];
      const double reach = r + d.radius_m;
      const double sx = dx(d.position_m.x(), from.x());
      if (std::abs(sx) >= reach * (1.0 - kContactSlack)) return;
      const double y = d.position_m.y() + std::sqrt(reach * reach - sx * sx);
      if (y > from.y() + kContactSlack * reach) return;  // above the disk: not in its way
      if (y > best.centre.y()) best = {{from.x(), y}, j};
    });
    return best;
  }

  // Roll down the support's circle, away from its top, to the next event: the floor, another
  // disk, or the support's equator (then it falls again).
  Resting roll(const Resting& state, double r, std::mt19937_64& rng) const {
    const Disk& support = placed_[state.support];
    const Eigen::Vector2d centre = state.centre;
    const double reach = r + support.radius_m;
    const double sx = dx(support.position_m.x(), centre.x());
    double side = sx > 0 ? 1.0 : -1.0;
    if (std::abs(sx) < kContactSlack * reach) side = (rng() & 1U) ? 1.0 : -1.0;  // right on top
    const double start = std::atan2(side * sx, centre.y() - support.position_m.y());
    const auto point_at = [&](double angle) {
      Eigen::Vector2d p = support.position_m +
                          reach * Eigen::Vector2d(side * std::sin(angle), std::cos(angle));
      p.x() = domain_.periodic_x ? wrap_x(p.x(), domain_.length_m) : p.x();
      return p;
    };
    const double equator = 0.5 * std::numbers::pi;
    double first = equator;
    int next_support = -1;
    bool floor = false;
    // Floor: the centre's height support.y + reach cos(angle) falls to r.
    const double floor_cos = (r - support.position_m.y()) / reach;
    if (floor_cos > -1.0 && floor_cos < 1.0) {
      const double angle = std::acos(floor_cos);
      if (angle > start + kContactSlack && angle <= first) {
        first = angle;
        floor = true;
      }
    }
    // A closed box's end walls: the centre reaches x = r or x = L - r and is cradled there.
    bool end_wall = false;
    if (!domain_.periodic_x) {
      const double bound = side > 0 ? domain_.length_m - r : r;
      // Already against the wall it rolls toward: cradled by the wall and its support.
      if (side * (bound - centre.x()) <= kContactSlack * reach) return {centre, -1};
      const double sine = side * (bound - support.position_m.x()) / reach;
      if (sine >= 0.0 && sine < 1.0) {
        const double angle = std::asin(sine);
        if (angle > start + kContactSlack && angle < first) {
          first = angle;
          end_wall = true;
          floor = false;
        }
      }
    }
    grid_.for_each_near(support.position_m.x(), reach + r + largest_radius_m_, [&](int k) {
      if (k == state.support) return;
      const Disk& other = placed_[k];
      const double other_reach = r + other.radius_m;
      const Eigen::Vector2d d(dx(support.position_m.x(), other.position_m.x()),
                              other.position_m.y() - support.position_m.y());
      const double distance = d.norm();
      if (distance >= reach + other_reach || distance <= std::abs(reach - other_reach)) return;
      // The two points at `reach` from the support and `other_reach` from the other disk.
      const double along = (reach * reach - other_reach * other_reach + distance * distance) /
                           (2.0 * distance);
      const double across = std::sqrt(std::max(0.0, reach * reach - along * along));
      const Eigen::Vector2d unit = d / distance;
      const Eigen::Vector2d normal(-unit.y(), unit.x());
      for (const double sign : {1.0, -1.0}) {
        const Eigen::Vector2d p = along * unit + sign * across * normal;
        const double angle = std::atan2(side * p.x(), p.y());
        if (angle > start + kContactSlack && angle < first) {
          first = angle;
          next_support = k;
          floor = false;
          end_wall = false;
        }
      }
    });
    const Eigen::Vector2d end = point_at(first);
    if (floor) {
      Resting on_floor{{end.x(), r}, -1};
      on_floor.on_floor = true;
      return on_floor;
    }
    if (end_wall) return {end, -1};
    if (next_support < 0) return drop(end, r, state.support);  // past the equator: fall again
    // Cradled when the two contacts' normal forces can carry the weight with both pushing
    // (Cramer's rule for N1 n1 + N2 n2 = up, n from each support to the disk).
    const Eigen::Vector2d n1 =
        Eigen::Vector2d(dx(support.position_m.x(), end.x()), end.y() - support.position_m.y())
            .normalized();
    const Disk& blocker = placed_[next_support];
    const Eigen::Vector2d n2 =
        Eigen::Vector2d(dx(blocker.position_m.x(), end.x()), end.y() - blocker.position_m.y())
            .normalized();
    const double det = n1.x() * n2.y() - n1.y() * n2.x();
    const bool cradled = det != 0.0 && -n2.x() / det >= 0.0 && n1.x() / det >= 0.0;
    if (cradled) return {end, -1, {state.support, next_support}, {n1, n2}};
    // Otherwise it rolls on down the disk it ran into, if that disk is below its centre. A
    // blocker above the centre with no cradle is a wedge: it rests there, and the DEM settling
    // that follows resolves the rare pile that is not quite stable.
    if (n2.y() <= 0.0) return {end, -1};
    return {end, next_support};
  }

  Domain domain_;
  ColumnGrid grid_;
  double largest_radius_m_;
  std::vector<Disk> placed_;
};

double draw_diameter(const BedSizes& sizes, std::mt19937_64& rng) {
  if (sizes.distribution == SizeDistribution::kUniform) {
    std::uniform_real_distribution<double> uniform(sizes.min_diameter_m, sizes.max_diameter_m);
    return uniform(rng);
  }
  std::lognormal_distribution<double> log_normal(std::log(sizes.median_diameter_m),
                                                 std::log(sizes.geometric_std));
  for (;;) {
    const double d = log_normal(rng);
    if (d >= sizes.min_diameter_m && d <= sizes.max_diameter_m) return d;
  }
}

}  // namespace

std::vector<Disk> deposit_bed(const BedDeposit& bed, const Domain& domain) {
  std::mt19937_64 rng(bed.seed);
  std::uniform_real_distribution<double> along(0.0, domain.length_m);
  Depositor depositor(domain, bed.sizes.max_diameter_m);
  SupportNetwork network(bed.cradle_friction);
  const double pipe_area_m2 = domain.length_m * domain.height_m;
  double solid_area_m2 = 0.0;
  // A fill stops after as many consecutive misses as the pipe holds of its largest disks
  // across, ten times over: by then its surface has no hollow left below the height.
  const int misses_to_stop =
      10 * std::max(1, static_cast<int>(domain.length_m / bed.sizes.min_diameter_m));
  int misses = 0;
  for (;;) {
    const int placed = static_cast<int>(depositor.placed().size());
    if (bed.count > 0 && placed == bed.count) break;
    if (bed.count <= 0 && bed.solid_fraction && solid_area_m2 >= *bed.solid_fraction * pipe_area_m2)
      break;
    if (bed.count <= 0 && !bed.solid_fraction && (!bed.bed_height_m || misses >= misses_to_stop))
      break;
    const double radius_m = 0.5 * draw_diameter(bed.sizes, rng);
    // A spot where the disk would tip a disk below it out of its cradle is not kept: the disk
    // is dropped again elsewhere, and if it fits nowhere it is kept at the lowest spot it found
    // (not the last, which would grow spikes on the surface).
    Resting rest;
    bool found = false;
    const double weight = radius_m * radius_m;  // one density: the weight goes as the area
    for (int attempt = 0; attempt < kRedrawsForANetworkFit; ++attempt) {
      double x_m = along(rng);
      if (!domain.periodic_x) x_m = std::clamp(x_m, radius_m, domain.length_m - radius_m);
      const Resting candidate = depositor.rest_position(x_m, radius_m, rng);
      if (depositor.overlaps_placed(candidate.centre, radius_m)) continue;
      // A drop again may end only where the network can check it, or on the floor: an end wall
      // or a wedge, unchecked, would gather the misfits (a column grew against a closed pipe's
      // end wall until the bed no longer fitted).
      const bool checked = candidate.cradle[0] >= 0;
      if (!bed.stable_network || candidate.on_floor || (!checked && attempt == 0) ||
          (checked && network.fits(candidate.cradle[0], candidate.cradle_normal[0],
                                   candidate.cradle[1], candidate.cradle_normal[1], weight))) {
        rest = candidate;
        found = true;
        break;
      }
      if (!found || candidate.centre.y() < rest.centre.y()) rest = candidate;
      found = true;
    }
    if (!found) {
      std::ostringstream message;
      message << "deposit_bed: disk " << placed + 1 << " (radius " << radius_m
              << " m) found no place that overlaps nothing in " << kRedrawsForANetworkFit
              << " drops";
      throw std::runtime_error(message.str());
    }
    const Eigen::Vector2d centre = rest.centre;
    const double top_m = centre.y() + radius_m;
    if (bed.count <= 0 && !bed.solid_fraction && top_m > *bed.bed_height_m) {
      ++misses;
      continue;
    }
    if (top_m > domain.height_m) {
      std::ostringstream message;
      message << "the bed does not fit in the pipe: disk " << placed + 1 << " would rest with its "
              << "top at " << top_m << " m, above the pipe's " << domain.height_m
              << " m; give fewer disks or a lower bed_height_m or solid_fraction";
      throw std::runtime_error(message.str());
    }
    misses = 0;
    Disk disk = make_disk(placed + 1, radius_m, bed.density_kg_m3, bed.thickness_m);
    disk.position_m = centre;
    depositor.add(disk);
    if (rest.cradle[0] >= 0)
      network.add_cradled(rest.cradle[0], rest.cradle_normal[0], rest.cradle[1],
                          rest.cradle_normal[1], weight);
    else
      network.add_fixed();
    solid_area_m2 += std::numbers::pi * radius_m * radius_m;
  }
  return depositor.placed();
}

}  // namespace pf::dem
