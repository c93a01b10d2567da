// The 3D pipe's fused pull stream-collide kernel (see pipe_fluid_solver.hpp).
#include "engine/lbm/pipe_fluid_solver.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/lbm/lattice_collision.hpp"

namespace pf::lbm {

namespace {

using L = D3Q19;
constexpr int kQ3 = L::kQ;

int wrap_index(int i, int n) { return ((i % n) + n) % n; }

PipeCrossSection cross_section_for(const PipeLatticeParameters& p) {
  if (p.boundary == CrossSectionBoundary::kRoundPipe) return round_pipe_cross_section(p.diameter);
  PipeCrossSection box;
  box.n = p.box_cells;
  box.radius = 0;
  box.centre = 0.5 * p.box_cells;
  return box;
}

// The sources of one row: row_k[i] is the start of the row population i is
// pulled from and shift_k[i] its x offset; s_k = row_k + shift_k is unit
// stride for every interior column (1 <= x <= nx - 2), the seams wrap.
struct RowPointers {
  const double* row1[kQ3];
  const double* row2[kQ3];
  const double* s1[kQ3];
  const double* s2[kQ3];
  int shift1[kQ3], shift2[kQ3];
  double a[kQ3], b[kQ3];
  double* dst[kQ3];
};

struct KernelInputs {
  RowRelaxation relaxation;
  double les_coefficient;  // 18 C_s^2
  Vector<3> accel;
  bool conserve_mass;
};

struct Sums {
  double mass = 0, mx = 0, my = 0, mz = 0, max_u2 = 0;
};

// Streams one cell: f_i = a s1 + b s2; the mass correction moves the wall
// links' gain against half-way bounce-back, sum (a - 1) s1 + b s2, out of the
// rest population (s1 is the bounced population f_out(x) on every wall link).
template <bool kWallRow>
inline void stream_cell(double (&f)[kQ3], const double (&v1)[kQ3], const double (&v2)[kQ3],
                        const RowPointers& p, bool conserve_mass) {
  if constexpr (!kWallRow) {
#pragma GCC unroll 32
    for (int i = 0; i < kQ3; ++i) f[i] = v1[i];
  } else {
    double gain = 0;
#pragma GCC unroll 32
    for (int i = 0; i < kQ3; ++i) {
      f[i] = p.a[i] * v1[i] + p.b[i] * v2[i];
      gain += (p.a[i] - 1.0) * v1[i] + p.b[i] * v2[i];
    }
    if (conserve_mass) f[0] -= gain;
  }
}

// Collides one streamed cell, stores it at column x and returns its moments for the sums.
template <CollisionOperator kOp, bool kLes, bool kForce>
inline LatticeCollided<L> collide_and_store(double (&f)[kQ3], double* const (&dst)[kQ3], int x,
                                            const KernelInputs& k) {
  const LatticeCollided<L> c =
      lattice_collide<L, kOp, kLes, kForce>(f, k.relaxation, k.les_coefficient, k.accel);
#pragma GCC unroll 32
  for (int i = 0; i < kQ3; ++i) dst[i][x] = f[i];
  return c;
}

inline double speed2(const LatticeCollided<L>& c) {
  return c.u[0] * c.u[0] + c.u[1] * c.u[1] + c.u[2] * c.u[2];
}

}  // namespace

PipeFluidSolver::PipeFluidSolver(const PipeLatticeParameters& lattice,
                                 const CollisionParameters& collision)
    : lattice_(lattice), collision_(collision), section_(cross_section_for(lattice)) {
  if (!(collision.tau0 > 0.5)) throw std::invalid_argument("PipeFluidSolver: tau0 must exceed 1/2");
  if (collision.smagorinsky_constant < 0)
    throw std::invalid_argument("PipeFluidSolver: the Smagorinsky constant must be >= 0");
  if (lattice.nx < 1) throw std::invalid_argument("PipeFluidSolver: nx must be >= 1");
  if (lattice.boundary == CrossSectionBoundary::kRoundPipe && !(lattice.diameter >= 2))
    throw std::invalid_argument("PipeFluidSolver: the pipe needs a diameter of at least 2 cells");
  if (lattice.boundary == CrossSectionBoundary::kPeriodic && lattice.box_cells < 1)
    throw std::invalid_argument("PipeFluidSolver: the box needs at least one cell across");
  const int n = section_.n;
  fluid_.assign(std::size_t(n) * n, 0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      fluid_[std::size_t(k) * n + j] =
          lattice.boundary == CrossSectionBoundary::kPeriodic || section_.is_fluid(j, k);
  if (lattice.boundary == CrossSectionBoundary::kRoundPipe) links_ = lbm::wall_links(section_);
  current_ = PipeLattice(lattice.nx, n);
  next_ = PipeLattice(lattice.nx, n);
  plan_rows();
  // Solid cells keep rest equilibrium in both lattices; nothing reads them.
  for (PipeLattice* field : {&current_, &next_})
#pragma GCC unroll 32
    for (int i = 0; i < kQ3; ++i) std::fill_n(field->direction(i), field->cells(), L::kWeight[i]);
}

void PipeFluidSolver::plan_rows() {
  const int n = section_.n;
  const bool periodic = lattice_.boundary == CrossSectionBoundary::kPeriodic;
  fluid_rows_.clear();
  std::size_t next_link = 0;
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      if (!is_fluid(j, k)) continue;
      RowPlan plan{k * n + j, false, {}};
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
      }
      fluid_rows_.push_back(plan);
    }
  }
  row_totals_.resize(fluid_rows_.size());
}

void PipeFluidSolver::initialize_equilibrium(std::span<const double> rho, std::span<const double> ux,
                                             std::span<const double> uy,
                                             std::span<const double> uz) {
  const std::size_t cells = current_.cells();
  if (rho.size() != cells || ux.size() != cells || uy.size() != cells || uz.size() != cells)
    throw std::invalid_argument("PipeFluidSolver::initialize_equilibrium: field size mismatch");
  const int nx = current_.nx();
  for (const RowPlan& plan : fluid_rows_) {
    for (int x = 0; x < nx; ++x) {
      const std::size_t c = std::size_t(plan.row) * nx + x;
#pragma GCC unroll 32
      for (int i = 0; i < kQ3; ++i)
        current_.direction(i)[c] = lattice_equilibrium<L>(i, rho[c], {ux[c], uy[c], uz[c]});
    }
  }
}

namespace {

// One row: the seam columns (every column when nx < 3) wrap along the axis;
// the interior is one SIMD loop over unit-stride sources, as the 2D kernel's.
template <CollisionOperator kOp, bool kLes, bool kForce, bool kWallRow>
Sums stream_collide_row(const KernelInputs k, const RowPointers& p, int nx) {
  Sums s;
  for (int x : {0, nx - 1}) {
    double v1[kQ3], v2[kQ3], f[kQ3];
#pragma GCC unroll 32
    for (int i = 0; i < kQ3; ++i) {
      v1[i] = p.row1[i][wrap_index(x + p.shift1[i], nx)];
      v2[i] = p.row2[i][wrap_index(x + p.shift2[i], nx)];
    }
    stream_cell<kWallRow>(f, v1, v2, p, k.conserve_mass);
    const LatticeCollided<L> c = collide_and_store<kOp, kLes, kForce>(f, p.dst, x, k);
    s.mass += c.rho;
    s.mx += c.rho * c.u[0];
    s.my += c.rho * c.u[1];
    s.mz += c.rho * c.u[2];
    s.max_u2 = std::max(s.max_u2, speed2(c));
    if (nx == 1) return s;
  }
  // Local copies: the stores through dst must not make the compiler reload them.
  const double* s1[kQ3];
  const double* s2[kQ3];
  double* dst[kQ3];
  double a[kQ3], b[kQ3];
  for (int i = 0; i < kQ3; ++i) {
    s1[i] = p.s1[i];
    s2[i] = p.s2[i];
    dst[i] = p.dst[i];
    a[i] = p.a[i];
    b[i] = p.b[i];
  }
  double mass = 0, mx = 0, my = 0, mz = 0, max_u2 = 0;
#pragma omp simd reduction(+ : mass, mx, my, mz) reduction(max : max_u2)
  for (int x = 1; x < nx - 1; ++x) {
    double f[kQ3];
    if constexpr (kWallRow) {
      double gain = 0;
#pragma GCC unroll 32
      for (int i = 0; i < kQ3; ++i) {
        const double v1 = s1[i][x], v2 = s2[i][x];
        f[i] = a[i] * v1 + b[i] * v2;
        gain += (a[i] - 1.0) * v1 + b[i] * v2;
      }
      if (k.conserve_mass) f[0] -= gain;
    } else {
#pragma GCC unroll 32
      for (int i = 0; i < kQ3; ++i) f[i] = s1[i][x];
    }
    const LatticeCollided<L> c = collide_and_store<kOp, kLes, kForce>(f, dst, x, k);
    mass += c.rho;
    mx += c.rho * c.u[0];
    my += c.rho * c.u[1];
    mz += c.rho * c.u[2];
    max_u2 = std::max(max_u2, speed2(c));
  }
  s.mass += mass;
  s.mx += mx;
  s.my += my;
  s.mz += mz;
  s.max_u2 = std::max(s.max_u2, max_u2);
  return s;
}

template <CollisionOperator kOp, bool kLes, bool kForce>
Sums dispatch_row(const KernelInputs& k, const RowPointers& p, int nx, bool wall_row) {
  return wall_row ? stream_collide_row<kOp, kLes, kForce, true>(k, p, nx)
                  : stream_collide_row<kOp, kLes, kForce, false>(k, p, nx);
}

template <CollisionOperator kOp>
Sums dispatch_les_force(const KernelInputs& k, const RowPointers& p, int nx, bool wall_row,
                        bool les, bool force) {
  if (les) return force ? dispatch_row<kOp, true, true>(k, p, nx, wall_row)
                        : dispatch_row<kOp, true, false>(k, p, nx, wall_row);
  return force ? dispatch_row<kOp, false, true>(k, p, nx, wall_row)
               : dispatch_row<kOp, false, false>(k, p, nx, wall_row);
}

}  // namespace

PipeStepTotals PipeFluidSolver::step() {
  const double cs = collision_.smagorinsky_constant;
  const KernelInputs k{{collision_.tau0, 1.0 / collision_.tau0}, 18.0 * cs * cs,
                       {accel_[0], accel_[1], accel_[2]}, lattice_.conserve_mass};
  const bool les = cs != 0.0;
  const bool force = accel_[0] != 0.0 || accel_[1] != 0.0 || accel_[2] != 0.0;
  const int nx = current_.nx();
  const long rows = static_cast<long>(fluid_rows_.size());
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) {
    const RowPlan& plan = fluid_rows_[r];
    RowPointers p;
#pragma GCC unroll 32
    for (int i = 0; i < kQ3; ++i) {
      const Pull& pull = plan.pulls[i];
      p.row1[i] = current_.direction(pull.dir1) + std::ptrdiff_t(pull.row1) * nx;
      p.row2[i] = current_.direction(pull.dir2) + std::ptrdiff_t(pull.row2) * nx;
      p.shift1[i] = pull.shift1;
      p.shift2[i] = pull.shift2;
      p.s1[i] = p.row1[i] + pull.shift1;
      p.s2[i] = p.row2[i] + pull.shift2;
      p.a[i] = pull.a;
      p.b[i] = pull.b;
      p.dst[i] = next_.direction(i) + std::ptrdiff_t(plan.row) * nx;
    }
    const Sums s = collision_.op == CollisionOperator::kRegularized
                       ? dispatch_les_force<CollisionOperator::kRegularized>(
                             k, p, nx, plan.has_wall_links, les, force)
                       : dispatch_les_force<CollisionOperator::kBgk>(k, p, nx,
                                                                     plan.has_wall_links, les, force);
    row_totals_[r] = {s.mass, {s.mx, s.my, s.mz}, s.max_u2};
  }
  current_.raw().swap(next_.raw());
  // Rows are reduced in order: the totals do not depend on the thread count.
  PipeStepTotals total;
  for (const PipeStepTotals& r : row_totals_) {
    total.mass += r.mass;
    for (int a = 0; a < 3; ++a) total.momentum[a] += r.momentum[a];
    total.max_speed2 = std::max(total.max_speed2, r.max_speed2);
  }
  return total;
}

void PipeFluidSolver::compute_macroscopic(PipeMacroscopic& out) const {
  const std::size_t cells = current_.cells();
  out.rho.assign(cells, 0.0);
  out.ux.assign(cells, 0.0);
  out.uy.assign(cells, 0.0);
  out.uz.assign(cells, 0.0);
  const int nx = current_.nx();
  const Vector<3> g{accel_[0], accel_[1], accel_[2]};
  const long rows = static_cast<long>(fluid_rows_.size());
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) {
    const RowPlan& plan = fluid_rows_[r];
    for (int x = 0; x < nx; ++x) {
      double f[kQ3];
      double gain = 0;
#pragma GCC unroll 32
      for (int i = 0; i < kQ3; ++i) {
        const Pull& pull = plan.pulls[i];
        const double v1 = current_.direction(pull.dir1)[std::size_t(pull.row1) * nx +
                                                        wrap_index(x + pull.shift1, nx)];
        const double v2 = current_.direction(pull.dir2)[std::size_t(pull.row2) * nx +
                                                        wrap_index(x + pull.shift2, nx)];
        f[i] = pull.a * v1 + pull.b * v2;
        gain += (pull.a - 1.0) * v1 + pull.b * v2;
      }
      if (lattice_.conserve_mass) f[0] -= gain;
      const Moments<L> m = lattice_moments<L>(f, g);
      const std::size_t c = std::size_t(plan.row) * nx + x;
      out.rho[c] = m.rho;
      out.ux[c] = m.u[0];
      out.uy[c] = m.u[1];
      out.uz[c] = m.u[2];
    }
  }
}

}  // namespace pf::lbm
