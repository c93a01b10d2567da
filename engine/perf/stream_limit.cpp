// Pure streaming copy for the bandwidth limit (see stream_limit.hpp).
#include "engine/perf/stream_limit.hpp"

namespace pf::perf {

void stream_copy(const lbm::LbmField& in, lbm::LbmField& out) {
  const int nx = in.nx();
  const int ny = in.ny();
  // The nine arrays are copied side by side in one loop over x, as the fluid
  // kernel reads and writes them (18 concurrent streams), so the limit is the
  // bandwidth of that access pattern, not of one array at a time.
#pragma omp parallel for schedule(static)
  for (int y = 0; y < ny; ++y) {
    const double* src[lbm::kQ];
    double* dst[lbm::kQ];
    for (int i = 0; i < lbm::kQ; ++i) {
      src[i] = in.direction(i) + static_cast<std::ptrdiff_t>(y) * nx;
      dst[i] = out.direction(i) + static_cast<std::ptrdiff_t>(y) * nx;
    }
#pragma omp simd
    for (int x = 0; x < nx; ++x) {
      for (int i = 0; i < lbm::kQ; ++i) dst[i][x] = src[i][x];
    }
  }
}

namespace {

// The kQ direction arrays of `rows` rows of nx cells side by side, each read
// and written back in place (one lattice, no write-allocate): the limit of an
// in-place scheme (AA pattern, esoteric twist). The sign flip keeps the store
// from being elided.
template <int kQ, class Lattice>
void negate_in_place(Lattice& field, long rows, int nx) {
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) {
    double* row[kQ];
    for (int i = 0; i < kQ; ++i) row[i] = field.direction(i) + r * nx;
#pragma omp simd
    for (int x = 0; x < nx; ++x) {
      for (int i = 0; i < kQ; ++i) row[i][x] = -row[i][x];
    }
  }
}

}  // namespace

void stream_in_place(lbm::LbmField& field) { negate_in_place<lbm::kQ>(field, field.ny(), field.nx()); }

void stream_in_place(lbm::PipeLattice& field) {
  negate_in_place<lbm::D3Q19::kQ>(field, static_cast<long>(field.n()) * field.n(), field.nx());
}

void stream_copy(const lbm::PipeLattice& in, lbm::PipeLattice& out) {
  constexpr int kQ3 = lbm::D3Q19::kQ;
  const int nx = in.nx();
  const long rows = static_cast<long>(in.n()) * in.n();
#pragma omp parallel for schedule(static)
  for (long r = 0; r < rows; ++r) {
    const double* src[kQ3];
    double* dst[kQ3];
    for (int i = 0; i < kQ3; ++i) {
      src[i] = in.direction(i) + r * nx;
      dst[i] = out.direction(i) + r * nx;
    }
#pragma omp simd
    for (int x = 0; x < nx; ++x) {
      for (int i = 0; i < kQ3; ++i) dst[i][x] = src[i][x];
    }
  }
}

}  // namespace pf::perf
