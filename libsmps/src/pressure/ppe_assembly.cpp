#include "smps/pressure/ppe_assembly.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

namespace {

// Unknowns: which particles carry one, in particle order.
void number_unknowns(const std::vector<ParticleKind>& kind, const std::vector<std::uint8_t>& surface,
                     bool with_surface, PpeSystem& sys) {
  const std::size_t np = kind.size();
  sys.unknown_of.assign(np, -1);
  sys.particle_of.clear();
  for (std::size_t i = 0; i < np; ++i) {
    if (kind[i] != ParticleKind::Dummy && (with_surface || !surface[i])) {
      sys.unknown_of[i] = static_cast<int>(sys.particle_of.size());
      sys.particle_of.push_back(static_cast<std::uint32_t>(i));
    }
  }
}

// Rows are sized in a first pass, an upper bound (on squared distances alone,
// where a pair within rounding of the support's edge may still have w = 0, or
// the list row's length: exact_row_bounds), and written in a second pass that
// evaluates each weight once; a row that came out shorter is closed up here,
// in order.
void close_up_rows(CsrMatrix& A, const std::vector<int>& fill) {
  int out = 0;
  for (int r = 0; r < A.rows; ++r) {
    const int begin = A.row_ptr[r], len = fill[static_cast<std::size_t>(r)];
    if (out != begin)
      for (int e = 0; e < len; ++e) {
        A.col[static_cast<std::size_t>(out + e)] = A.col[static_cast<std::size_t>(begin + e)];
        A.val[static_cast<std::size_t>(out + e)] = A.val[static_cast<std::size_t>(begin + e)];
      }
    A.row_ptr[r] = out;
    out += len;
  }
  A.row_ptr[A.rows] = out;
  A.col.resize(static_cast<std::size_t>(out));
  A.val.resize(static_cast<std::size_t>(out));
}

// Whether pass 1 counts each row's entries on the squared distances or takes
// the list row's length, a looser bound that costs no pass over the pairs.
// On one thread the loose bound is faster (the rows are closed up in one
// sequential copy); from the size the loops run threaded on, the exact count
// keeps the matrix's peak memory at its entries (about 30 a row in 2D, against
// 50 listed pairs).
bool exact_row_bounds(int rows) { return static_cast<std::size_t>(rows) >= kParallelMinItems; }

// The reduced system (the original layout): rows of the particles off the
// surface, entries where w > 0 between them.
template <int Dim>
void assemble_reduced(const PairGeometry<Dim>& pairs, const Kernel& laplacian, const std::vector<ParticleKind>& kind,
                      const std::vector<std::uint8_t>& surface,
                      const std::vector<double>& source, const std::vector<double>& pressure, double coef,
                      double diagonal_shift, PpeSystem& sys) {
  number_unknowns(kind, surface, false, sys);
  const int n = static_cast<int>(sys.particle_of.size());
  CsrMatrix& A = sys.matrix;
  A.rows = n;
  A.row_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  const auto& list = pairs.list();
  const auto& idx = list.indices();
  // Pass 1: row lengths (diagonal + unknown neighbours), an upper bound.
  parallel_for(n, [&](int r) {
    const std::uint32_t i = sys.particle_of[static_cast<std::size_t>(r)];
    int len = 1;
    if (!exact_row_bounds(n)) {
      len += static_cast<int>(list.end(i) - list.begin(i));
    } else {
      Pair<Dim> p;
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k)
        if (sys.unknown_of[idx[k]] >= 0 && pairs.within(laplacian, i, k, p)) ++len;
    }
    A.row_ptr[static_cast<std::size_t>(r) + 1] = len;
  });
  for (int r = 0; r < n; ++r) A.row_ptr[r + 1] += A.row_ptr[r];
  A.col.resize(static_cast<std::size_t>(A.row_ptr[n]));
  A.val.resize(static_cast<std::size_t>(A.row_ptr[n]));
  sys.rhs.resize(n);
  sys.solution.resize(n);
  sys.row_fill.resize(static_cast<std::size_t>(n));
  bool shorter = false;
  // Pass 2: entries, in sorted column order (list rows are sorted and the
  // unknown numbering follows particle order; the diagonal goes in place).
  parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static) reduction(|| : shorter)
    for (int r = 0; r < n; ++r) {
      const std::uint32_t i = sys.particle_of[static_cast<std::size_t>(r)];
      int pos = A.row_ptr[r];
      int diag_pos = -1;
      double diag = diagonal_shift;
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        const std::uint32_t j = idx[k];
        if (kind[j] == ParticleKind::Dummy) continue;
        Pair<Dim> p;
        if (!pairs.weighted(laplacian, i, k, p)) continue;
        const double a = coef * p.w;
        diag += a;
        const int c = sys.unknown_of[j];
        if (c < 0) continue;  // Dirichlet neighbour: p_j = 0
        if (diag_pos < 0 && c > r) {
          diag_pos = pos++;
        }
        A.col[static_cast<std::size_t>(pos)] = c;
        A.val[static_cast<std::size_t>(pos)] = -a;
        ++pos;
      }
      if (diag_pos < 0) diag_pos = pos++;
      A.col[static_cast<std::size_t>(diag_pos)] = r;
      A.val[static_cast<std::size_t>(diag_pos)] = diag;
      sys.rhs[r] = source[i];
      sys.solution[r] = pressure[i];
      sys.row_fill[static_cast<std::size_t>(r)] = pos - A.row_ptr[r];
      shorter = shorter || pos < A.row_ptr[r + 1];
    }
  });
  if (shorter) close_up_rows(A, sys.row_fill);
}

// Every fluid and wall particle is an unknown. With `list_pattern` every
// listed pair gets an entry (and the pattern is only written when `write_pattern`);
// otherwise only the pairs with w > 0 between particles off the surface.
// Off the surface a row is the reduced system's row, with the same value
// in every entry, summed in the same order; a surface row is d p_i = 0.
template <int Dim>
void assemble_all(const PairGeometry<Dim>& pairs, const Kernel& laplacian, const std::vector<ParticleKind>& kind,
                  const std::vector<std::uint8_t>& surface, const std::vector<double>& source,
                  const std::vector<double>& pressure, double coef, double diagonal_shift, bool list_pattern,
                  bool write_pattern, PpeSystem& sys) {
  const int n = static_cast<int>(sys.particle_of.size());
  CsrMatrix& A = sys.matrix;
  const auto& list = pairs.list();
  const auto& idx = list.indices();
  // An entry (i, j) with w = w_lap(r_ij), j a fluid or wall neighbour, i's unknown r.
  auto has_entry = [&](std::uint32_t i, std::uint32_t k, double w) {
    return list_pattern || (w > 0.0 && !surface[i] && !surface[idx[k]]);
  };
  if (write_pattern) {
    A.rows = n;
    A.row_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
    parallel_for(n, [&](int r) {
      const std::uint32_t i = sys.particle_of[static_cast<std::size_t>(r)];
      // (an upper bound unless list_pattern: see close_up_rows)
      int len = 1;
      if (!list_pattern && !exact_row_bounds(n)) {
        len += static_cast<int>(list.end(i) - list.begin(i));
      } else {
        Pair<Dim> p;
        for (std::uint32_t k = list.begin(i); k < list.end(i); ++k)
          if (kind[idx[k]] != ParticleKind::Dummy &&
              (list_pattern || (!surface[i] && !surface[idx[k]] && pairs.within(laplacian, i, k, p))))
            ++len;
      }
      A.row_ptr[static_cast<std::size_t>(r) + 1] = len;
    });
    for (int r = 0; r < n; ++r) A.row_ptr[r + 1] += A.row_ptr[r];
    A.col.resize(static_cast<std::size_t>(A.row_ptr[n]));
    A.val.resize(static_cast<std::size_t>(A.row_ptr[n]));
  }
  sys.rhs.resize(n);
  sys.solution.resize(n);
  sys.row_fill.resize(static_cast<std::size_t>(n));
  bool shorter = false;
  parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static) reduction(|| : shorter)
    for (int r = 0; r < n; ++r) {
      const std::uint32_t i = sys.particle_of[static_cast<std::size_t>(r)];
      const bool on_surface = surface[i] != 0;
      int pos = A.row_ptr[r];
      int diag_pos = -1;
      double diag = diagonal_shift;
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        const std::uint32_t j = idx[k];
        if (kind[j] == ParticleKind::Dummy) continue;
        Pair<Dim> p;
        const double w = pairs.within(laplacian, i, k, p) ? laplacian.value(p.d) : 0.0;
        const double a = w > 0.0 ? coef * w : 0.0;
        if (w > 0.0) diag += a;
        if (!has_entry(i, k, w)) continue;
        const int c = sys.unknown_of[j];
        if (diag_pos < 0 && c > r) diag_pos = pos++;
        if (write_pattern) A.col[static_cast<std::size_t>(pos)] = c;
        A.val[static_cast<std::size_t>(pos)] = (on_surface || surface[j]) ? 0.0 : -a;
        ++pos;
      }
      if (diag_pos < 0) diag_pos = pos++;
      // A surface row keeps the scale of its neighbours' rows (a lone particle: 1).
      if (on_surface && !(diag > 0.0)) diag = 1.0;
      if (write_pattern) A.col[static_cast<std::size_t>(diag_pos)] = r;
      A.val[static_cast<std::size_t>(diag_pos)] = diag;
      sys.rhs[r] = on_surface ? 0.0 : source[i];
      sys.solution[r] = on_surface ? 0.0 : pressure[i];
      sys.row_fill[static_cast<std::size_t>(r)] = pos - A.row_ptr[r];
      shorter = shorter || pos < A.row_ptr[r + 1];
    }
  });
  if (shorter) close_up_rows(A, sys.row_fill);  // only where the pattern was just written from w
}

}  // namespace

template <int Dim>
void assemble_ppe(const PairGeometry<Dim>& pairs, const Kernel& laplacian, const std::vector<ParticleKind>& kind,
                  const std::vector<std::uint8_t>& surface,
                  const std::vector<double>& source, const std::vector<double>& pressure, double coef,
                  double diagonal_shift, PpeSystem& sys, PpeLayout layout, long particle_order) {
  CsrMatrix& A = sys.matrix;
  const auto& list = pairs.list();
  if (layout == PpeLayout::Reduced) {
    assemble_reduced(pairs, laplacian, kind, surface, source, pressure, coef, diagonal_shift, sys);
    sys.layout = layout;
    A.pattern = ++sys.stamps;
    A.numbering = ++sys.stamps;
    return;
  }
  // The wider layouts keep their numbering while the particles keep their
  // order and number, and the list pattern while the list does too.
  const bool same_numbering = sys.layout == layout && sys.particle_order == particle_order &&
                              sys.unknown_of.size() == kind.size() && !sys.particle_of.empty();
  if (!same_numbering) {
    number_unknowns(kind, surface, true, sys);
    A.numbering = ++sys.stamps;
  }
  const bool list_pattern = layout == PpeLayout::ListPattern;
  const bool write_pattern = !list_pattern || !same_numbering || sys.list_build != list.builds();
  assemble_all(pairs, laplacian, kind, surface, source, pressure, coef, diagonal_shift, list_pattern, write_pattern, sys);
  if (write_pattern) A.pattern = ++sys.stamps;
  sys.layout = layout;
  sys.particle_order = particle_order;
  sys.list_build = list.builds();
}

template void assemble_ppe<2>(const PairGeometry<2>&, const Kernel&, const std::vector<ParticleKind>&,
                              const std::vector<std::uint8_t>&, const std::vector<double>&,
                              const std::vector<double>&, double, double, PpeSystem&, PpeLayout, long);
template void assemble_ppe<3>(const PairGeometry<3>&, const Kernel&, const std::vector<ParticleKind>&,
                              const std::vector<std::uint8_t>&, const std::vector<double>&,
                              const std::vector<double>&, double, double, PpeSystem&, PpeLayout, long);

}  // namespace smps
