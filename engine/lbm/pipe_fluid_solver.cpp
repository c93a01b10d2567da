// The 3D pipe's fused stream-collide kernel, pull or AA (see pipe_fluid_solver.hpp).
#include "engine/lbm/pipe_fluid_solver.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "engine/lbm/lattice_collision.hpp"

namespace pf::lbm {

namespace {

using L = D3Q19;
constexpr int kQ3 = L::kQ;

int wrap_index(int i, int n) { return ((i % n) + n) % n; }

// The directions with c_x = +1 (as many as with c_x = -1): five in D3Q19.
constexpr std::size_t crossing_directions() {
  std::size_t count = 0;
  for (int i = 0; i < kQ3; ++i) count += L::kC[i][0] > 0 ? 1 : 0;
  return count;
}

PipeCrossSection cross_section_for(const PipeLatticeParameters& p) {
  if (p.boundary == CrossSectionBoundary::kRoundPipe) return round_pipe_cross_section(p.diameter);
  if (p.boundary == CrossSectionBoundary::kSquareDuct) return square_duct_cross_section(p.box_cells);
  PipeCrossSection box;
  box.n = p.box_cells;
  box.radius = 0;
  box.centre = 0.5 * p.box_cells;
  return box;
}

// The sources of one row: row_k[i] is the start of the row population i is
// pulled from and shift_k[i] its x offset; s_k = row_k + shift_k is unit
// stride for every interior column (1 <= x <= nx - 2); at the seams a source
// beyond the slab is the ghost value below_k[i] (x = -1) or above_k[i] (x = nx).
// Real is the storage type; every source of population i is population i or
// its opposite (plan_rows), of the same weight, so the kernel widens it with
// w_i (load_population) and rounds the collided f_i once (store_population).
template <class Real>
struct RowPointers {
  const Real* row1[kQ3];
  const Real* row2[kQ3];
  const Real* s1[kQ3];
  const Real* s2[kQ3];
  const Real* below1[kQ3];
  const Real* below2[kQ3];
  const Real* above1[kQ3];
  const Real* above2[kQ3];
  int shift1[kQ3], shift2[kQ3];
  double a[kQ3], b[kQ3];
  Real* dst[kQ3];
  // dst[i] = dst[0] + i * dst_stride (one allocation), which the SIMD
  // collision stores through: a base and a stride are an affine address to
  // the vectorizer, a pointer loaded from dst[i] needed scatter stores.
  std::ptrdiff_t dst_stride;
  // Wall-function rows: the cell's own post-collision populations and each
  // wall link's moving-wall weight (0 off the links).
  const Real* self[kQ3];
  double wall_term[kQ3];
  // The AA neighbour pass writes in place: each column's collided population
  // opp(i) goes back where its population i came from, primary[i][x +
  // shift1[i]] (a row of the lattice) or at a seam the ghost value
  // primary_below[i] / primary_above[i]; the chunk is collided into a buffer
  // first (write_back_chunk).
  bool write_back;
  Real* primary[kQ3];
  Real* primary_below[kQ3];
  Real* primary_above[kQ3];
};

constexpr bool opposites_weigh_the_same() {
  for (int i = 0; i < kQ3; ++i)
    if (L::kWeight[i] != L::kWeight[L::opposite(i)]) return false;
  return true;
}
static_assert(opposites_weigh_the_same(), "a pull from the opposite direction is widened with w_i");

template <class Real>
inline double widened(Real stored, int i) {
  return load_population<Real, L>(stored, i);
}

struct KernelInputs {
  RowRelaxation relaxation;  // the row's base
  double les_coefficient;  // 18 C_s^2
  Vector<3> accel;
  bool conserve_mass;
  // Wall-function rows only: the model, the cells' wall distance and the unit
  // radial vector (y, z).
  const PipeWallFunction* wall_function;
  double wall_distance;
  double radial_y, radial_z;
  double wall_share;  // wall area per wall cell (the perimeter 2 pi R over the wall cells of a plane)
};

// Per-plane sums of one layer of rows, each an array over the slab's columns
// (the largest speed needs no order: a maximum is exact).
constexpr int kSumsPerPlane = 4;
// `row` is scratch of the same shape for one row's moments.
struct PlaneSums {
  double *mass, *mx, *my, *mz;
  double* row;
  // The row's radial bin's mass and momentum per plane (null without bins).
  double *bin_mass, *bin_mx;
};

template <class Real>
inline Real seam_source(const Real* row, const Real* below, const Real* above, int x, int nx) {
  return x < 0 ? *below : x >= nx ? *above : row[x];
}

inline double speed2(const LatticeCollided<L>& c) {
  return c.u[0] * c.u[0] + c.u[1] * c.u[1] + c.u[2] * c.u[2];
}

// The buffers of one halo exchange (doubles: a stored float survives float ->
// double -> float exactly).
struct HaloBuffers {
  std::span<double> to_previous, to_next, from_previous, from_next;
};

// One exchange of the populations that cross the cuts, five directions each
// way for every fluid row, in one fixed order on both sides: send(i, row)
// gives each value, which travels to the next rank for c_x(i) > 0 if
// outgoing_goes_up (to the previous one otherwise), and receive(i, row, v)
// takes what arrived for the same (i, row) from the other side (collective).
template <class Rows, class Send, class Receive>
void halo_round(SlabCommunicator& comm, const Rows& fluid_rows, const HaloBuffers& halo,
                bool outgoing_goes_up, Send&& send, Receive&& receive) {
  std::size_t to_next = 0, to_previous = 0;
  for (int i = 0; i < kQ3; ++i) {
    if (L::kC[i][0] == 0) continue;
    const bool up = (L::kC[i][0] > 0) == outgoing_goes_up;
    for (const auto& r : fluid_rows)
      (up ? halo.to_next[to_next++] : halo.to_previous[to_previous++]) = send(i, r.row);
  }
  comm.exchange_with_neighbours(halo.to_previous, halo.to_next, halo.from_previous, halo.from_next);
  std::size_t from_previous = 0, from_next = 0;
  for (int i = 0; i < kQ3; ++i) {
    if (L::kC[i][0] == 0) continue;
    const bool up = (L::kC[i][0] > 0) == outgoing_goes_up;
    for (const auto& r : fluid_rows)
      receive(i, r.row, up ? halo.from_previous[from_previous++] : halo.from_next[from_next++]);
  }
}

}  // namespace

PipeFluidSolver::PipeFluidSolver(const PipeLatticeParameters& lattice,
                                 const CollisionParameters& collision, SlabCommunicator& comm)
    : lattice_(lattice), collision_(collision), section_(cross_section_for(lattice)), comm_(comm) {
  if (!(collision.tau0 > 0.5)) throw std::invalid_argument("PipeFluidSolver: tau0 must exceed 1/2");
  if (collision.smagorinsky_constant < 0)
    throw std::invalid_argument("PipeFluidSolver: the Smagorinsky constant must be >= 0");
  if (lattice.nx < 1) throw std::invalid_argument("PipeFluidSolver: nx must be >= 1");
  if (lattice.boundary == CrossSectionBoundary::kRoundPipe && !(lattice.diameter >= 2))
    throw std::invalid_argument("PipeFluidSolver: the pipe needs a diameter of at least 2 cells");
  if (lattice.boundary != CrossSectionBoundary::kRoundPipe && lattice.box_cells < 1)
    throw std::invalid_argument("PipeFluidSolver: the box needs at least one cell across");
  const int n = section_.n;
  fluid_.assign(std::size_t(n) * n, 0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      fluid_[std::size_t(k) * n + j] =
          lattice.boundary == CrossSectionBoundary::kPeriodic || section_.is_fluid(j, k);
  if (lattice.boundary != CrossSectionBoundary::kPeriodic) links_ = lbm::wall_links(section_);
  slab_ = axis_slab(lattice.nx, comm.rank(), comm.ranks());
  if (lattice.precision == PopulationPrecision::kFloat32) populations_.emplace<Populations<float>>();
  plan_rows();
  const bool aa = lattice.streaming == StreamingScheme::kAa;
  std::visit(
      [&](auto& pop) {
        using Real = std::remove_reference_t<decltype(pop.current.raw()[0])>;
        pop.current = BasicPipeLattice<Real>(slab_.planes, n);
        if (!aa) pop.next = BasicPipeLattice<Real>(slab_.planes, n);
        // Solid cells keep rest equilibrium in both lattices; nothing reads them.
        for (BasicPipeLattice<Real>* field : {&pop.current, &pop.next})
#pragma GCC unroll 32
          for (int i = 0; i < kQ3; ++i)
            std::fill_n(field->direction(i), field->cells(), store_population<Real, L>(L::kWeight[i], i));
        const std::size_t plane = std::size_t(n) * n;
        pop.ghost_below.assign(kQ3 * plane, Real(0));
        pop.ghost_above.assign(kQ3 * plane, Real(0));
        if (!aa) return;
        pop.second_sources.assign(second_sources_.size() * slab_.planes, Real(0));
        pop.wall_self.assign(wall_self_plans_.size() * kQ3 * slab_.planes, Real(0));
      },
      populations_);
  const std::size_t crossing = crossing_directions() * fluid_rows_.size();
  halo_send_below_.assign(crossing, 0.0);
  halo_send_above_.assign(crossing, 0.0);
  halo_from_below_.assign(crossing, 0.0);
  halo_from_above_.assign(crossing, 0.0);
  exchange_halo();
}

void PipeFluidSolver::plan_rows() {
  const int n = section_.n;
  const bool periodic = lattice_.boundary == CrossSectionBoundary::kPeriodic;
  fluid_rows_.clear();
  layer_begin_.clear();
  plan_of_row_.assign(std::size_t(n) * n, -1);
  std::size_t next_link = 0;
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      if (!is_fluid(j, k)) continue;
      RowPlan plan{k * n + j, false, {}, 0.0, {0.0, 0.0}, {}, {}, -1};
      plan.second_source.fill(-1);
      if (!periodic) {
        const double r = section_.radial_distance(j, k);
        plan.wall_distance = section_.radius - r;
        if (r > 0) plan.radial = {(j + 0.5 - section_.centre) / r, (k + 0.5 - section_.centre) / r};
      }
#pragma GCC unroll 32
      for (int i = 0; i < kQ3; ++i) {
        const int cx = L::kC[i][0], cy = L::kC[i][1], cz = L::kC[i][2];
        const int sj = periodic ? wrap_index(j - cy, n) : j - cy;
        const int sk = periodic ? wrap_index(k - cz, n) : k - cz;
        const int row = sk * n + sj;
        plan.pulls[i] = {i, row, -cx, 1.0, i, row, -cx, 0.0};
      }
      // The links of this cell (wall_links() orders them by k, j, direction).
      while (next_link < links_.size() && links_[next_link].k == k && links_[next_link].j == j) {
        const WallLink& link = links_[next_link++];
        const int out = link.outgoing, in = L::opposite(out);
        const int self = k * n + j;
        // The returning population in = opposite(out) arrives from the wall.
        Pull pull{out, self, 0, 1.0, out, self, 0, 0.0};  // half-way bounce-back
        if (lattice_.wall == WallRule::kInterpolated) {
          const double q = link.q;
          const int bj = j + L::kC[in][1], bk = k + L::kC[in][2];  // one cell further from the wall
          if (q >= 0.5) {
            pull = {out, self, 0, 0.5 / q, in, self, 0, 1.0 - 0.5 / q};
          } else if (is_fluid(bj, bk)) {
            pull = {out, self, 0, 2.0 * q, out, bk * n + bj, L::kC[in][0], 1.0 - 2.0 * q};
          }
          // Otherwise (a thin gap with no second fluid cell) half-way bounce-back.
        }
        plan.pulls[in] = pull;
        plan.has_wall_links = true;
        // Moving-wall weight 2 w / c_s^2, over 2q where Bouzidi's q >= 1/2 rule applies.
        const bool far = lattice_.wall == WallRule::kInterpolated && link.q >= 0.5;
        plan.wall_term[in] = 6.0 * L::kWeight[in] / (far ? 2.0 * link.q : 1.0);
      }
      if (fluid_rows_.empty() || fluid_rows_.back().row / n != k)
        layer_begin_.push_back(fluid_rows_.size());
      plan_of_row_[plan.row] = static_cast<int>(fluid_rows_.size());
      fluid_rows_.push_back(plan);
    }
  }
  layer_begin_.push_back(fluid_rows_.size());
  // AA: the pass inputs another cell may overwrite before the kernel reads them.
  second_sources_.clear();
  wall_self_plans_.clear();
  if (lattice_.streaming == StreamingScheme::kAa) {
    for (std::size_t r = 0; r < fluid_rows_.size(); ++r) {
      RowPlan& plan = fluid_rows_[r];
      for (int i = 0; i < kQ3; ++i) {
        if (plan.pulls[i].b == 0.0) continue;
        plan.second_source[i] = static_cast<int>(second_sources_.size());
        second_sources_.push_back({static_cast<int>(r), i});
      }
      if (!plan.has_wall_links) continue;
      plan.wall_self = static_cast<int>(wall_self_plans_.size());
      wall_self_plans_.push_back(static_cast<int>(r));
    }
  }
  layer_sums_.assign((layer_begin_.size() - 1) * kSumsPerPlane * std::size_t(nx()), 0.0);
  row_relaxation_.assign(fluid_rows_.size(), {collision_.tau0, 1.0 / collision_.tau0});
  std::size_t wall_rows = 0;
  for (const RowPlan& plan : fluid_rows_) wall_rows += plan.has_wall_links ? 1 : 0;
  constexpr double kPi = 3.14159265358979323846;
  wall_share_ = wall_rows > 0 ? 2.0 * kPi * section_.radius / static_cast<double>(wall_rows) : 0.0;
}

void PipeFluidSolver::set_cell_relaxation(std::span<const double> tau0) {
  if (tau0.size() != std::size_t(section_.n) * section_.n)
    throw std::invalid_argument("PipeFluidSolver::set_cell_relaxation: one value per cross-section cell expected");
  for (std::size_t r = 0; r < fluid_rows_.size(); ++r) {
    const double tau = tau0[fluid_rows_[r].row];
    if (!(tau > 0.5))
      throw std::invalid_argument("PipeFluidSolver::set_cell_relaxation: tau must exceed 1/2");
    row_relaxation_[r] = {tau, 1.0 / tau};
  }
}

void PipeFluidSolver::set_radial_bins(std::span<const int> bin_of_cell, int bins) {
  if (bin_of_cell.size() != std::size_t(section_.n) * section_.n || bins < 0)
    throw std::invalid_argument("PipeFluidSolver::set_radial_bins: one bin per cross-section cell expected");
  row_bin_.assign(fluid_rows_.size(), -1);
  for (std::size_t r = 0; r < fluid_rows_.size(); ++r) {
    const int b = bin_of_cell[fluid_rows_[r].row];
    if (b >= bins) throw std::invalid_argument("PipeFluidSolver::set_radial_bins: bin out of range");
    row_bin_[r] = b;
  }
  bins_ = bins;
  const std::size_t layers = layer_begin_.size() - 1;
  layer_bin_sums_.assign(layers * bins * 2 * std::size_t(nx()), 0.0);
  bin_mass_.assign(bins, 0.0);
  bin_momentum_x_.assign(bins, 0.0);
}

void PipeFluidSolver::initialize_equilibrium(std::span<const double> rho, std::span<const double> ux,
                                             std::span<const double> uy,
                                             std::span<const double> uz) {
  const std::size_t cells = this->cells();
  if (rho.size() != cells || ux.size() != cells || uy.size() != cells || uz.size() != cells)
    throw std::invalid_argument("PipeFluidSolver::initialize_equilibrium: field size mismatch");
  const int nx = this->nx();
  streamed_in_place_ = false;  // every fluid slot is written in the pull layout
  std::visit(
      [&](auto& pop) {
        using Real = std::remove_reference_t<decltype(pop.current.raw()[0])>;
        for (const RowPlan& plan : fluid_rows_) {
          for (int x = 0; x < nx; ++x) {
            const std::size_t c = std::size_t(plan.row) * nx + x;
#pragma GCC unroll 32
            for (int i = 0; i < kQ3; ++i)
              pop.current.direction(i)[c] = store_population<Real, L>(
                  lattice_equilibrium<L>(i, rho[c], {ux[c], uy[c], uz[c]}), i);
          }
        }
      },
      populations_);
  exchange_halo();
}

namespace {

// A row is streamed and collided in chunks of kRowChunk columns: the chunk's
// streamed populations (float64, direction by direction) and the wall rows'
// mass correction stay in L1 between the two.
constexpr int kRowChunk = 128;
// The collision loop's width: eight float64 lanes of AVX-512. A chunk's
// columns are collided in whole blocks of kLanes, and a remainder as one more
// block that ends at the chunk's end, so that no column goes through the
// scalar remainder loop: a column collided twice reads the same streamed
// values and writes the same bits (the pull kernel writes the other lattice,
// AA's local pass slots the chunk has already streamed, its neighbour pass a
// buffer).
constexpr int kLanes = 8;

struct StreamedChunk {
  alignas(64) double f[kQ3][kRowChunk];
  alignas(64) double gain[kRowChunk];
  // Wall-function rows: each column's wall-parallel velocity u_s and its
  // body acceleration with the wall law's force (wall_function_columns).
  alignas(64) double slip[3][kRowChunk];
  alignas(64) double accel[3][kRowChunk];
};

// A wall-function row's columns [begin, end): their wall links return as from
// a wall moving with the cell's own last wall-parallel velocity u_s (Bouzidi's
// moving-wall term, added in stream_chunk), so that they carry (almost) no
// shear, and the wall law's stress -u_tau^2 u_s/|u_s| over the cell's share of
// the wall is a Guo force on it. Column by column: the wall law is a call.
template <class Real>
void wall_function_columns(const RowPointers<Real>& p, int begin, int end, const KernelInputs& k,
                           StreamedChunk& chunk) {
  for (int x = begin; x < end; ++x) {
    double rho = 0, j[3] = {0, 0, 0};
#pragma GCC unroll 32
    for (int i = 0; i < kQ3; ++i) {
      const double g = widened(p.self[i][x], i);
      rho += g;
      for (int d = 0; d < 3; ++d) j[d] += L::kC[i][d] * g;
    }
    double u[3] = {j[0] / rho, j[1] / rho, j[2] / rho};
    const double radial = u[1] * k.radial_y + u[2] * k.radial_z;
    u[1] -= radial * k.radial_y;
    u[2] -= radial * k.radial_z;
    const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    double accel[3] = {k.accel[0], k.accel[1], k.accel[2]};
    if (speed > 0) {
      const double u_tau = k.wall_function->friction_velocity(speed, k.wall_distance);
      const double a = u_tau * u_tau * k.wall_share / speed;
      for (int d = 0; d < 3; ++d) accel[d] -= a * u[d];
    }
    for (int d = 0; d < 3; ++d) {
      chunk.slip[d][x - begin] = u[d];
      chunk.accel[d][x - begin] = accel[d];
    }
  }
}

// Streams columns [begin, end) of a row into chunk.f[i][x - begin]: f_i = a s1
// + b s2 (+ the moving-wall term with kWallFunction, from chunk.slip), where
// the mass correction moves the wall links' gain against half-way
// bounce-back, sum_i (a - 1) s1 + b s2 (+ the same term), summed in direction
// order, out of the rest population (s1 is the bounced population f_out(x) on
// every wall link). The seam columns x = 0 and nx - 1 read the ghost planes
// beyond the slab; every other source is unit stride.
template <bool kWallRow, bool kWallFunction, class Real>
void stream_chunk(const RowPointers<Real>& p, int nx, int begin, int end, bool conserve_mass,
                  StreamedChunk& chunk) {
  static_assert(kWallRow || !kWallFunction, "a wall function acts on wall rows");
  const int width = end - begin;
  const int inner_begin = std::max(begin, 1), inner_end = std::min(end, nx - 1);
  if constexpr (kWallRow) std::fill_n(chunk.gain, width, 0.0);
#pragma GCC unroll 1
  for (int i = 0; i < kQ3; ++i) {
    double* const f = chunk.f[i];
    double* const gain = chunk.gain;
    const Real* const s1 = p.s1[i];
    const Real* const s2 = p.s2[i];
    const double a = p.a[i], b = p.b[i];
    const double wall_term = p.wall_term[i];
    const double cx = L::kC[i][0], cy = L::kC[i][1], cz = L::kC[i][2];
    // Column x's pull from its two sources.
    const auto pull = [&](int x, double v1, double v2) {
      if constexpr (kWallFunction) {
        const int c = x - begin;
        const double wall =
            wall_term * (cx * chunk.slip[0][c] + cy * chunk.slip[1][c] + cz * chunk.slip[2][c]);
        f[c] = a * v1 + b * v2 + wall;
        gain[c] += (a - 1.0) * v1 + b * v2 + wall;
      } else if constexpr (kWallRow) {
        f[x - begin] = a * v1 + b * v2;
        gain[x - begin] += (a - 1.0) * v1 + b * v2;
      } else {
        f[x - begin] = v1;
      }
    };
    const auto stream_seam = [&](int x) {
      const double v1 = widened(seam_source(p.row1[i], p.below1[i], p.above1[i], x + p.shift1[i], nx), i);
      const double v2 =
          kWallRow ? widened(seam_source(p.row2[i], p.below2[i], p.above2[i], x + p.shift2[i], nx), i) : 0.0;
      pull(x, v1, v2);
    };
    if (begin == 0) stream_seam(0);
    if (end == nx && nx > 1) stream_seam(nx - 1);
    if constexpr (kWallRow) {
#pragma omp simd
      for (int x = inner_begin; x < inner_end; ++x) pull(x, widened(s1[x], i), widened(s2[x], i));
    } else {
#pragma omp simd
      for (int x = inner_begin; x < inner_end; ++x) f[x - begin] = widened(s1[x], i);
    }
  }
  if constexpr (kWallRow) {
    if (conserve_mass)
      for (int x = 0; x < width; ++x) chunk.f[0][x] -= chunk.gain[x];
  }
}

// The AA neighbour pass's collided chunk, as stored, direction by direction.
template <class Real>
struct CollidedChunk {
  alignas(64) Real f[kQ3][kRowChunk];
};

// Writes the collided columns [begin, end) back in place (RowPointers::primary):
// population opp(i) into the slot population i was read from, so that every
// cell writes exactly the slots it read and the next local pass finds its
// arriving f_i in its own slot opp(i).
template <class Real>
void write_back_chunk(const RowPointers<Real>& p, int nx, int begin, int end,
                      const CollidedChunk<Real>& collided) {
#pragma GCC unroll 1
  for (int i = 0; i < kQ3; ++i) {
    const Real* const from = collided.f[L::opposite(i)];
    const int shift = p.shift1[i];
    Real* const to = p.primary[i] + shift;
    const int inner_begin = std::max(begin, -shift), inner_end = std::max(inner_begin, std::min(end, nx - shift));
    for (int x = begin; x < inner_begin; ++x) *p.primary_below[i] = from[x - begin];
#pragma omp simd
    for (int x = inner_begin; x < inner_end; ++x) to[x] = from[x - begin];
    for (int x = inner_end; x < end; ++x) *p.primary_above[i] = from[x - begin];
  }
}

// Each column's density and momentum, for the plane sums after the row.
struct RowMoments {
  double *mass, *mx, *my, *mz;
};

// Collides the streamed column `column` of a chunk into column x of the row,
// stores its moments and returns its u^2. Its locals live here rather than in
// the SIMD loop of collide_columns: OpenMP privatizes the loop's own locals
// per lane before inlining, and a private LatticeCollided (with its array u)
// would need scatter stores, which left the loop scalar.
template <CollisionOperator kOp, bool kLes, bool kForce, bool kColumnAccel, class Real>
[[gnu::always_inline]] inline double collide_column(const StreamedChunk& chunk, int column, int x,
                                                    Real* const dst, const std::ptrdiff_t dst_stride,
                                                    const int dst_offset,
                                                    const RowRelaxation relaxation,
                                                    double les_coefficient, const Vector<3>& accel,
                                                    const RowMoments& out) {
  double f[kQ3];
#pragma GCC unroll 32
  for (int i = 0; i < kQ3; ++i) f[i] = chunk.f[i][column];
  Vector<3> g = accel;
  if constexpr (kColumnAccel) g = {chunk.accel[0][column], chunk.accel[1][column], chunk.accel[2][column]};
  const LatticeCollided<L> cell = lattice_collide<L, kOp, kLes, kForce>(f, relaxation, les_coefficient, g);
#pragma GCC unroll 32
  for (int i = 0; i < kQ3; ++i) dst[i * dst_stride + x - dst_offset] = store_population<Real, L>(f[i], i);
  out.mass[x] = cell.rho;
  out.mx[x] = cell.rho * cell.u[0];
  out.my[x] = cell.rho * cell.u[1];
  out.mz[x] = cell.rho * cell.u[2];
  return speed2(cell);
}

// Collides the streamed columns [begin, begin + count) of a chunk that starts
// at column chunk_begin (collide_column) into dst[i dst_stride + x -
// dst_offset] and returns their largest u^2 (a
// maximum: exact in any order). A count that is a multiple of kLanes runs in
// AVX-512 iterations only. Each lane's arithmetic is the scalar operator's,
// with no contraction (engine/CMakeLists.txt), so a cell's bits do not depend
// on the lane or on where a rank's seams are.
template <CollisionOperator kOp, bool kLes, bool kForce, bool kColumnAccel, class Real>
double collide_columns(const StreamedChunk& chunk, int chunk_begin, int begin, int count, Real* const dst,
                       const std::ptrdiff_t dst_stride, const int dst_offset, const KernelInputs& k,
                       const RowMoments& out) {
  const RowRelaxation relaxation = k.relaxation;
  const double les_coefficient = k.les_coefficient;
  const Vector<3> accel = k.accel;
  const int offset = begin - chunk_begin;
  double max_u2 = 0;
#pragma omp simd reduction(max : max_u2)
  for (int c = 0; c < count; ++c)
    max_u2 = std::max(max_u2, collide_column<kOp, kLes, kForce, kColumnAccel>(
                                  chunk, offset + c, begin + c, dst, dst_stride, dst_offset, relaxation,
                                  les_coefficient, accel, out));
  return max_u2;
}

// One row, chunk by chunk: stream (stream_chunk, after wall_function_columns
// with a wall function) and collide (collide_columns) every column, in the AA
// neighbour pass through a buffer written back in place (write_back_chunk),
// then add each column's moments to its plane's sums; returns the row's
// largest u^2.
template <CollisionOperator kOp, bool kLes, bool kForce, bool kWallRow, bool kWallFunction, class Real>
double stream_collide_row(const KernelInputs& k, const RowPointers<Real>& p, int nx, const PlaneSums& sums) {
  // A wall function's force makes every column forced, each with its own acceleration.
  constexpr bool kForced = kForce || kWallFunction;
  const RowMoments moments{sums.row, sums.row + nx, sums.row + 2 * nx, sums.row + 3 * nx};
  StreamedChunk chunk;
  CollidedChunk<Real> collided;
  Real* const dst = p.write_back ? collided.f[0] : p.dst[0];
  const std::ptrdiff_t dst_stride = p.write_back ? kRowChunk : p.dst_stride;
  double max_u2 = 0;
  for (int begin = 0; begin < nx; begin += kRowChunk) {
    const int end = std::min(nx, begin + kRowChunk);
    const int dst_offset = p.write_back ? begin : 0;
    if constexpr (kWallFunction) wall_function_columns(p, begin, end, k, chunk);
    stream_chunk<kWallRow, kWallFunction>(p, nx, begin, end, k.conserve_mass, chunk);
    const int width = end - begin;
    const int whole = width < kLanes ? width : width - width % kLanes;
    max_u2 = std::max(max_u2, collide_columns<kOp, kLes, kForced, kWallFunction>(
                                  chunk, begin, begin, whole, dst, dst_stride, dst_offset, k, moments));
    if (whole < width)
      max_u2 = std::max(max_u2, collide_columns<kOp, kLes, kForced, kWallFunction>(
                                    chunk, begin, end - kLanes, kLanes, dst, dst_stride, dst_offset, k, moments));
    if (p.write_back) write_back_chunk(p, nx, begin, end, collided);
  }
  for (int x = 0; x < nx; ++x) {
    sums.mass[x] += moments.mass[x];
    sums.mx[x] += moments.mx[x];
    sums.my[x] += moments.my[x];
    sums.mz[x] += moments.mz[x];
  }
  if (sums.bin_mass) {
    for (int x = 0; x < nx; ++x) {
      sums.bin_mass[x] += moments.mass[x];
      sums.bin_mx[x] += moments.mx[x];
    }
  }
  return max_u2;
}

template <CollisionOperator kOp, bool kLes, bool kForce, class Real>
double dispatch_row(const KernelInputs& k, const RowPointers<Real>& p, int nx, bool wall_row,
                    const PlaneSums& sums) {
  if (!wall_row) return stream_collide_row<kOp, kLes, kForce, false, false>(k, p, nx, sums);
  return k.wall_function ? stream_collide_row<kOp, kLes, kForce, true, true>(k, p, nx, sums)
                         : stream_collide_row<kOp, kLes, kForce, true, false>(k, p, nx, sums);
}

template <CollisionOperator kOp, class Real>
double dispatch_les_force(const KernelInputs& k, const RowPointers<Real>& p, int nx, bool wall_row,
                        bool les, bool force, const PlaneSums& sums) {
  if (les) return force ? dispatch_row<kOp, true, true>(k, p, nx, wall_row, sums)
                        : dispatch_row<kOp, true, false>(k, p, nx, wall_row, sums);
  return force ? dispatch_row<kOp, false, true>(k, p, nx, wall_row, sums)
               : dispatch_row<kOp, false, false>(k, p, nx, wall_row, sums);
}

}  // namespace

PipeStepTotals PipeFluidSolver::step() {
  return std::visit([this](auto& pop) { return step_on(pop); }, populations_);
}

template <class Real>
PipeStepTotals PipeFluidSolver::step_on(Populations<Real>& pop) {
  const double cs = collision_.smagorinsky_constant;
  const KernelInputs base{{collision_.tau0, 1.0 / collision_.tau0},
                          18.0 * cs * cs,
                          {accel_[0], accel_[1], accel_[2]},
                          lattice_.conserve_mass,
                          wall_function_,
                          0.0,
                          0.0,
                          0.0,
                          wall_share_};
  const bool les = cs != 0.0;
  const bool force = accel_[0] != 0.0 || accel_[1] != 0.0 || accel_[2] != 0.0;
  const int nx = this->nx();
  const std::size_t plane = std::size_t(section_.n) * section_.n;
  const long layers = static_cast<long>(layer_begin_.size()) - 1;
  // AA: a neighbour pass reads where the pull kernel reads and writes in
  // place; a local pass reads each cell's slots opp(i) and writes slots i.
  const bool aa = lattice_.streaming == StreamingScheme::kAa;
  const bool local_pass = aa && streamed_in_place_;
  if (aa) gather_pass_inputs(pop);
  double max_u2 = 0;
#pragma omp parallel reduction(max : max_u2)
  {
  // Each thread's own row scratch.
  std::vector<double> row(std::size_t(kSumsPerPlane) * nx);
  // Layers differ in length across the circle; dynamic scheduling cannot change
  // the sums, each layer's rows are added in order.
#pragma omp for schedule(dynamic)
  for (long l = 0; l < layers; ++l) {
    double* sums = layer_sums_.data() + std::size_t(l) * kSumsPerPlane * nx;
    std::fill_n(sums, kSumsPerPlane * nx, 0.0);
    PlaneSums plane_sums{sums, sums + nx, sums + 2 * nx, sums + 3 * nx, row.data(), nullptr, nullptr};
    double* bin_sums = nullptr;
    if (bins_ > 0) {
      bin_sums = layer_bin_sums_.data() + std::size_t(l) * bins_ * 2 * nx;
      std::fill_n(bin_sums, std::size_t(bins_) * 2 * nx, 0.0);
    }
    for (std::size_t r = layer_begin_[l]; r < layer_begin_[l + 1]; ++r) {
      const RowPlan& plan = fluid_rows_[r];
      KernelInputs k = base;
      k.relaxation = row_relaxation_[r];
      k.wall_distance = plan.wall_distance;
      k.radial_y = plan.radial[0];
      k.radial_z = plan.radial[1];

      if (bin_sums && row_bin_[r] >= 0) {
        plane_sums.bin_mass = bin_sums + std::size_t(row_bin_[r]) * 2 * nx;
        plane_sums.bin_mx = plane_sums.bin_mass + nx;
      } else {
        plane_sums.bin_mass = plane_sums.bin_mx = nullptr;
      }
      RowPointers<Real> p;
      p.write_back = aa && !local_pass;
#pragma GCC unroll 32
      for (int i = 0; i < kQ3; ++i) {
        const Pull& pull = plan.pulls[i];
        Real* const own = pop.current.direction(i) + std::ptrdiff_t(plan.row) * nx;
        if (local_pass) {
          // Every arriving f_i's first source is the cell's own slot opp(i).
          Real* const arriving = pop.current.direction(L::opposite(i)) + std::ptrdiff_t(plan.row) * nx;
          p.row1[i] = p.row2[i] = p.below1[i] = p.below2[i] = p.above1[i] = p.above2[i] = arriving;
          p.shift1[i] = p.shift2[i] = 0;
        } else {
          Real* const first = pop.current.direction(pull.dir1) + std::ptrdiff_t(pull.row1) * nx;
          p.row1[i] = p.primary[i] = first;
          p.row2[i] = pop.current.direction(pull.dir2) + std::ptrdiff_t(pull.row2) * nx;
          p.below1[i] = p.primary_below[i] = pop.ghost_below.data() + pull.dir1 * plane + pull.row1;
          p.below2[i] = pop.ghost_below.data() + pull.dir2 * plane + pull.row2;
          p.above1[i] = p.primary_above[i] = pop.ghost_above.data() + pull.dir1 * plane + pull.row1;
          p.above2[i] = pop.ghost_above.data() + pull.dir2 * plane + pull.row2;
          p.shift1[i] = pull.shift1;
          p.shift2[i] = pull.shift2;
        }
        if (aa && plan.second_source[i] >= 0) {
          const Real* const second = pop.second_sources.data() + std::size_t(plan.second_source[i]) * nx;
          p.row2[i] = p.below2[i] = p.above2[i] = second;
          p.shift2[i] = 0;
        }
        p.s1[i] = p.row1[i] + p.shift1[i];
        p.s2[i] = p.row2[i] + p.shift2[i];
        p.a[i] = pull.a;
        p.b[i] = pull.b;
        // (The neighbour pass writes through primary instead.)
        p.dst[i] = aa ? own : pop.next.direction(i) + std::ptrdiff_t(plan.row) * nx;
        p.dst_stride = static_cast<std::ptrdiff_t>(aa ? pop.current.stride() : pop.next.stride());
        p.self[i] = aa && plan.wall_self >= 0
                        ? pop.wall_self.data() + (std::size_t(plan.wall_self) * kQ3 + i) * nx
                        : own;
        p.wall_term[i] = plan.wall_term[i];
      }
      const double row_max_u2 =
          collision_.op == CollisionOperator::kRegularized
              ? dispatch_les_force<CollisionOperator::kRegularized>(k, p, nx, plan.has_wall_links,
                                                                    les, force, plane_sums)
              : dispatch_les_force<CollisionOperator::kBgk>(k, p, nx, plan.has_wall_links, les,
                                                            force, plane_sums);
      max_u2 = std::max(max_u2, row_max_u2);
    }
  }
  }
  if (!aa) {
    pop.current.raw().swap(pop.next.raw());
    exchange_halo_on(pop);
  } else if (local_pass) {
    streamed_in_place_ = false;
    exchange_halo_on(pop);
  } else {
    streamed_in_place_ = true;
    return_ghost_writes_on(pop);
  }
  // Each plane's sums over the layers in order, then the planes in global order
  // (axis_totals): the totals depend on neither the thread nor the rank count.
  // The largest u^2 rides along as a fifth column of the first plane; the
  // radial bins' mass and momentum follow, in the same collective.
  constexpr int kTotals = kSumsPerPlane + 1;
  const int width = kTotals + 2 * bins_;
  std::vector<double> planes(std::size_t(nx) * width, 0.0);
  for (long l = 0; l < layers; ++l) {
    const double* sums = layer_sums_.data() + std::size_t(l) * kSumsPerPlane * nx;
    for (int c = 0; c < kSumsPerPlane; ++c)
      for (int x = 0; x < nx; ++x) planes[std::size_t(x) * width + c] += sums[std::size_t(c) * nx + x];
    if (bins_ == 0) continue;
    const double* bin_sums = layer_bin_sums_.data() + std::size_t(l) * bins_ * 2 * nx;
    for (int c = 0; c < 2 * bins_; ++c)
      for (int x = 0; x < nx; ++x)
        planes[std::size_t(x) * width + kTotals + c] += bin_sums[std::size_t(c) * nx + x];
  }
  planes[kSumsPerPlane] = max_u2;
  const auto maximum = std::make_unique<bool[]>(width);
  maximum[kSumsPerPlane] = true;
  const std::vector<double> t =
      axis_totals(comm_, slab_, planes, width, {maximum.get(), std::size_t(width)});
  for (int b = 0; b < bins_; ++b) {
    bin_mass_[b] = t[kTotals + 2 * b];
    bin_momentum_x_[b] = t[kTotals + 2 * b + 1];
  }
  return {t[0], {t[1], t[2], t[3]}, t[4]};
}

void PipeFluidSolver::exchange_halo() {
  std::visit(
      [this](auto& pop) {
        if (streamed_in_place_)
          return_ghost_writes_on(pop);
        else
          exchange_halo_on(pop);
      },
      populations_);
}

int PipeFluidSolver::streamed_row(int dir, int row) const {
  const int n = section_.n;
  int j = row % n + L::kC[dir][1], k = row / n + L::kC[dir][2];
  if (lattice_.boundary == CrossSectionBoundary::kPeriodic) {
    j = wrap_index(j, n);
    k = wrap_index(k, n);
  }
  if (j < 0 || k < 0 || j >= n || k >= n || !is_fluid(j, k)) return -1;
  return k * n + j;
}

PipeFluidSolver::Slot PipeFluidSolver::located(Slot s) const {
  if (!streamed_in_place_) return s;
  const int plan = plan_of_row_[s.row];
  if (plan < 0) throw std::logic_error("PipeFluidSolver: a population of a solid row has no slot");
  const Pull& first = fluid_rows_[plan].pulls[L::opposite(s.dir)];
  return {first.dir1, first.row1, s.shift + first.shift1};
}

template <class Pop>
auto& PipeFluidSolver::stored_at(Pop& pop, int n, int dir, int row, int x) {
  const std::size_t ghost = std::size_t(dir) * n * n + row;
  const int nx = pop.current.nx();
  return x < 0 ? pop.ghost_below[ghost]
               : x >= nx ? pop.ghost_above[ghost] : pop.current.direction(dir)[std::size_t(row) * nx + x];
}

template <class Real>
void PipeFluidSolver::gather_row(const Populations<Real>& pop, Slot s, Real* out) const {
  const Slot at = located(s);
  const int nx = this->nx();
  for (int x = 0; x < nx; ++x) out[x] = stored_at(pop, section_.n, at.dir, at.row, x + at.shift);
}

template <class Real>
void PipeFluidSolver::gather_pass_inputs(Populations<Real>& pop) {
  const int nx = this->nx();
  const long sources = static_cast<long>(second_sources_.size());
#pragma omp parallel for schedule(static)
  for (long s = 0; s < sources; ++s) {
    const SecondSource& source = second_sources_[s];
    const Pull& pull = fluid_rows_[source.plan].pulls[source.dir];
    gather_row(pop, {pull.dir2, pull.row2, pull.shift2}, pop.second_sources.data() + std::size_t(s) * nx);
  }
  if (!wall_function_) return;
  const long rows = static_cast<long>(wall_self_plans_.size());
#pragma omp parallel for schedule(static)
  for (long w = 0; w < rows; ++w) {
    const int row = fluid_rows_[wall_self_plans_[w]].row;
    for (int i = 0; i < kQ3; ++i)
      gather_row(pop, {i, row, 0}, pop.wall_self.data() + (std::size_t(w) * kQ3 + i) * nx);
  }
}

template <class Real>
void PipeFluidSolver::exchange_halo_on(Populations<Real>& pop) {
  // Every pull of direction d reads column x - c_x(d) or x (plan_rows), so only
  // the five directions with c_x = +1 leave a slab through its top plane and the
  // five with c_x = -1 through its bottom one, of the fluid rows only: a fifth
  // of the bytes of whole ghost planes.
  const int nx = this->nx();
  const std::size_t plane = std::size_t(section_.n) * section_.n;
  const HaloBuffers halo{halo_send_below_, halo_send_above_, halo_from_below_, halo_from_above_};
  halo_round(
      comm_, fluid_rows_, halo, true,
      [&](int i, int row) -> double {
        const Real* slots = pop.current.direction(i) + std::size_t(row) * nx;
        return L::kC[i][0] > 0 ? slots[nx - 1] : slots[0];
      },
      [&](int i, int row, double v) {
        (L::kC[i][0] > 0 ? pop.ghost_below : pop.ghost_above)[i * plane + row] = static_cast<Real>(v);
      });
  if (lattice_.closed_ends) reflect_at_end_walls(pop);
}

template <class Real>
void PipeFluidSolver::return_ghost_writes_on(Populations<Real>& pop) {
  // The seam cells of the neighbour pass wrote into the ghost slots they read
  // from (exchange_halo_on's), each the neighbour rank's slot, which the next
  // local pass reads there. A ghost slot whose row streams into a solid row
  // was read by no cell and goes nowhere; with closed ends nothing crosses
  // the end walls (return_end_wall_reflections).
  const int nx = this->nx();
  const std::size_t plane = std::size_t(section_.n) * section_.n;
  const bool from_above = !(lattice_.closed_ends && slab_.first + slab_.planes == slab_.global_planes);
  const bool from_below = !(lattice_.closed_ends && slab_.first == 0);
  const HaloBuffers halo{halo_send_below_, halo_send_above_, halo_from_below_, halo_from_above_};
  halo_round(
      comm_, fluid_rows_, halo, false,
      [&](int i, int row) -> double {
        return (L::kC[i][0] > 0 ? pop.ghost_below : pop.ghost_above)[i * plane + row];
      },
      [&](int i, int row, double v) {
        if (streamed_row(i, row) < 0) return;
        Real* const slots = pop.current.direction(i) + std::size_t(row) * nx;
        if (L::kC[i][0] > 0 && from_above) slots[nx - 1] = static_cast<Real>(v);
        if (L::kC[i][0] < 0 && from_below) slots[0] = static_cast<Real>(v);
      });
  if (lattice_.closed_ends) return_end_wall_reflections(pop);
}

template <class Real>
void PipeFluidSolver::return_end_wall_reflections(Populations<Real>& pop) {
  // The end cell read its f_i from the ghost slot reflect_at_end_walls filled
  // with its own f_opp(i) and wrote its collided f_opp(i) there: the next
  // local pass reads that half-way bounce-back in the cell's own slot opp(i).
  const int nx = this->nx();
  const std::size_t plane = std::size_t(section_.n) * section_.n;
  const bool bottom = slab_.first == 0;
  const bool top = slab_.first + slab_.planes == slab_.global_planes;
  for (int i = 0; i < kQ3; ++i) {
    const int cx = L::kC[i][0];
    if (cx == 0 || (cx > 0 && !bottom) || (cx < 0 && !top)) continue;
    const int column = cx > 0 ? 0 : nx - 1;
    const std::vector<Real>& ghost = cx > 0 ? pop.ghost_below : pop.ghost_above;
    Real* const arriving = pop.current.direction(L::opposite(i));
    for (const RowPlan& r : fluid_rows_) {
      const int cell_row = streamed_row(i, r.row);
      if (cell_row >= 0) arriving[std::size_t(cell_row) * nx + column] = ghost[i * plane + r.row];
    }
  }
}

template <class Real>
void PipeFluidSolver::reflect_at_end_walls(Populations<Real>& pop) {
  // A plain pull of direction i into cell (x_end, j, k) reads the ghost of row
  // (j - c_y, k - c_z); for a wall half-way beyond the end plane it must return
  // the cell's own outgoing f_opp(i), so that ghost holds it. Pulls from rows
  // outside the cross-section were already replaced by its wall links. The
  // ghost of direction i holds a stored f_opp(i), of the same weight as f_i.
  const int nx = this->nx(), n = section_.n;
  const std::size_t plane = std::size_t(n) * n;
  const bool bottom = slab_.first == 0;
  const bool top = slab_.first + slab_.planes == slab_.global_planes;
  for (int i = 0; i < kQ3; ++i) {
    const int cx = L::kC[i][0];
    if (cx == 0 || (cx > 0 && !bottom) || (cx < 0 && !top)) continue;
    const int column = cx > 0 ? 0 : nx - 1;
    std::vector<Real>& ghost = cx > 0 ? pop.ghost_below : pop.ghost_above;
    const Real* outgoing = pop.current.direction(L::opposite(i));
    for (const RowPlan& r : fluid_rows_) {
      const int cell_row = streamed_row(i, r.row);
      if (cell_row >= 0) ghost[i * plane + r.row] = outgoing[std::size_t(cell_row) * nx + column];
    }
  }
}

template <class Real>
double PipeFluidSolver::source(const Populations<Real>& pop, int dir, int row, int x) const {
  // located() keeps the direction or takes its opposite, of the same weight.
  const Slot at = located({dir, row, 0});
  return widened(stored_at(pop, section_.n, at.dir, at.row, x + at.shift), dir);
}

template <class Real>
void PipeFluidSolver::pull_cell(const Populations<Real>& pop, const RowPlan& plan, int x,
                                double (&f)[kQ3]) const {
  double gain = 0;
#pragma GCC unroll 32
  for (int i = 0; i < kQ3; ++i) {
    const Pull& pull = plan.pulls[i];
    const double v1 = source(pop, pull.dir1, pull.row1, x + pull.shift1);
    const double v2 = source(pop, pull.dir2, pull.row2, x + pull.shift2);
    f[i] = pull.a * v1 + pull.b * v2;
    gain += (pull.a - 1.0) * v1 + pull.b * v2;
  }
  if (lattice_.conserve_mass) f[0] -= gain;
}

double PipeFluidSolver::base_relaxation(std::size_t cell) const {
  const int plan = plan_of_row_.at(cell / nx());
  if (plan < 0) throw std::invalid_argument("PipeFluidSolver::base_relaxation: a solid cell");
  return row_relaxation_[plan].tau0;
}

void PipeFluidSolver::streamed_populations(std::size_t cell, double (&f)[kQ3]) const {
  const int nx = this->nx();
  const int plan = plan_of_row_.at(cell / nx);
  if (plan < 0) throw std::invalid_argument("PipeFluidSolver::streamed_populations: a solid cell");
  std::visit([&](const auto& pop) { pull_cell(pop, fluid_rows_[plan], static_cast<int>(cell % nx), f); },
             populations_);
}

void PipeFluidSolver::cell_populations(std::size_t cell, double (&f)[kQ3]) const {
  const int nx = this->nx();
  const int row = static_cast<int>(cell / nx), x = static_cast<int>(cell % nx);
  std::visit(
      [&](const auto& pop) {
        for (int i = 0; i < kQ3; ++i) f[i] = source(pop, i, row, x);
      },
      populations_);
}

void PipeFluidSolver::set_cell_populations(std::size_t cell, const double (&f)[kQ3]) {
  const int nx = this->nx();
  const int row = static_cast<int>(cell / nx), x = static_cast<int>(cell % nx);
  std::visit(
      [&](auto& pop) {
        using Real = std::remove_reference_t<decltype(*pop.current.direction(0))>;
        for (int i = 0; i < kQ3; ++i) {
          const Slot at = located({i, row, 0});
          stored_at(pop, section_.n, at.dir, at.row, x + at.shift) = store_population<Real, L>(f[i], i);
        }
      },
      populations_);
}

const PipeLattice& PipeFluidSolver::current() const {
  if (streamed_in_place_)
    throw std::logic_error("PipeFluidSolver::current(): the AA lattice holds the streamed layout after an odd step");
  if (const auto* pop = std::get_if<Populations<double>>(&populations_)) return pop->current;
  throw std::logic_error("PipeFluidSolver::current(): the lattice stores float32 (fluid.precision)");
}

PipeLattice& PipeFluidSolver::current() {
  return const_cast<PipeLattice&>(std::as_const(*this).current());
}

std::vector<double> PipeFluidSolver::stored_populations() const {
  return std::visit(
      [this](const auto& pop) {
        std::vector<double> stored = pop.current.unpadded();
        if (!streamed_in_place_) return stored;
        // Solid rows hold rest in either layout; the fluid rows' slots move.
        using Real = std::remove_cvref_t<decltype(pop.current.raw()[0])>;
        const std::size_t nx = static_cast<std::size_t>(this->nx());
        std::vector<Real> row(nx);
        for (const RowPlan& plan : fluid_rows_)
          for (int i = 0; i < kQ3; ++i) {
            gather_row(pop, {i, plan.row, 0}, row.data());
            std::copy(row.begin(), row.end(), stored.begin() + std::ptrdiff_t(i * cells() + plan.row * nx));
          }
        return stored;
      },
      populations_);
}

void PipeFluidSolver::restore_stored_populations(std::span<const double> stored) {
  const std::size_t cells = this->cells();
  if (stored.size() != kQ3 * cells)
    throw std::invalid_argument("PipeFluidSolver::restore_stored_populations: " +
                                std::to_string(stored.size()) + " values for a slab that holds " +
                                std::to_string(kQ3 * cells));
  std::visit(
      [&](auto& pop) {
        using Real = std::remove_reference_t<decltype(pop.current.raw()[0])>;
        for (int i = 0; i < kQ3; ++i)
          std::transform(stored.begin() + std::ptrdiff_t(i * cells),
                         stored.begin() + std::ptrdiff_t((i + 1) * cells), pop.current.direction(i),
                         [](double v) { return static_cast<Real>(v); });
      },
      populations_);
  streamed_in_place_ = false;
  exchange_halo();
}

void PipeFluidSolver::compute_macroscopic(PipeMacroscopic& out) const {
  const std::size_t cells = this->cells();
  out.rho.assign(cells, 0.0);
  out.ux.assign(cells, 0.0);
  out.uy.assign(cells, 0.0);
  out.uz.assign(cells, 0.0);
  const int nx = this->nx();
  const Vector<3> g{accel_[0], accel_[1], accel_[2]};
  const long rows = static_cast<long>(fluid_rows_.size());
  std::visit(
      [&](const auto& pop) {
#pragma omp parallel for schedule(static)
        for (long r = 0; r < rows; ++r) {
          const RowPlan& plan = fluid_rows_[r];
          for (int x = 0; x < nx; ++x) {
            double f[kQ3];
            pull_cell(pop, plan, x, f);
            const Moments<L> m = lattice_moments<L>(f, g);
            const std::size_t c = std::size_t(plan.row) * nx + x;
            out.rho[c] = m.rho;
            out.ux[c] = m.u[0];
            out.uy[c] = m.u[1];
            out.uz[c] = m.u[2];
          }
        }
      },
      populations_);
}

}  // namespace pf::lbm
