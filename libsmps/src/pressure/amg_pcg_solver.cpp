// HYPRE builds the hierarchy; everything HYPRE-specific stays in this file.
#include "smps/pressure/amg_pcg_solver.hpp"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_ls.h>
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "smps/common/parallel.hpp"

namespace smps {

namespace {

// Debian's HYPRE is built with MPI and calls it even on MPI_COMM_SELF, so
// the process needs MPI initialised once. A singleton process (no mpirun)
// with the shared-memory and TCP transports off starts in ~0.1 s instead of
// ~0.7 s; a caller that initialised MPI itself keeps its own settings.
void start_hypre_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
      setenv("OMPI_MCA_pml", "ob1", 0);
      setenv("OMPI_MCA_btl", "self", 0);
      int provided = 0;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided) != MPI_SUCCESS)
        throw std::runtime_error("AMG_PCG: MPI_Init failed (HYPRE needs MPI)");
      std::atexit([] {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised) MPI_Finalize();
      });
    }
    HYPRE_Init();
  });
}


// Rows [lo, hi) of thread t of nt.
inline int chunk_begin(int n, int t, int nt) {
  return static_cast<int>(static_cast<long long>(n) * t / nt);
}

template <class T>
struct Csr {
  int rows = 0, cols = 0;
  std::vector<int> rp, ci;
  std::vector<T> v;
};

template <class T>
Csr<T> copy_diag_block(hypre_ParCSRMatrix* m) {
  hypre_CSRMatrix* offd = hypre_ParCSRMatrixOffd(m);
  if (offd && hypre_CSRMatrixNumCols(offd) != 0) throw std::runtime_error("AMG_PCG: unexpected off-process block");
  hypre_CSRMatrix* d = hypre_ParCSRMatrixDiag(m);
  Csr<T> c;
  c.rows = hypre_CSRMatrixNumRows(d);
  c.cols = hypre_CSRMatrixNumCols(d);
  const HYPRE_Int* i = hypre_CSRMatrixI(d);
  const HYPRE_Int* j = hypre_CSRMatrixJ(d);
  const HYPRE_Complex* x = hypre_CSRMatrixData(d);
  const int nnz = c.rows > 0 ? i[c.rows] : 0;
  c.rp.assign(i, i + c.rows + 1);
  c.ci.assign(j, j + nnz);
  c.v.resize(static_cast<std::size_t>(nnz));
  for (int k = 0; k < nnz; ++k) c.v[static_cast<std::size_t>(k)] = static_cast<T>(x[k]);
  return c;
}

template <class T>
Csr<T> transpose(const Csr<T>& a) {
  Csr<T> t;
  t.rows = a.cols;
  t.cols = a.rows;
  t.rp.assign(static_cast<std::size_t>(t.rows) + 1, 0);
  for (int j : a.ci) ++t.rp[static_cast<std::size_t>(j) + 1];
  for (int r = 0; r < t.rows; ++r) t.rp[r + 1] += t.rp[r];
  t.ci.resize(a.ci.size());
  t.v.resize(a.v.size());
  std::vector<int> fill(t.rp.begin(), t.rp.end() - 1);
  for (int i = 0; i < a.rows; ++i)
    for (int k = a.rp[i]; k < a.rp[i + 1]; ++k) {
      const int p = fill[static_cast<std::size_t>(a.ci[k])]++;
      t.ci[static_cast<std::size_t>(p)] = i;
      t.v[static_cast<std::size_t>(p)] = a.v[static_cast<std::size_t>(k)];
    }
  return t;
}

}  // namespace

// Each row of `a` with its diagonal entry moved to the front (the entries
// before it shift one place right) for the object's lifetime, as a ParCSR
// diagonal block has it; the rows are as they were afterwards. Throws
// std::runtime_error, changing nothing, when a row has no diagonal.
class DiagonalFirst {
 public:
  explicit DiagonalFirst(CsrMatrix& a) : a_(a) {
    for (int r = 0; r < a_.rows; ++r)
      if (diagonal(r) < 0)
        throw std::runtime_error("AMG_PCG: row " + std::to_string(r) + " of the PPE has no diagonal entry");
    for (int r = 0; r < a_.rows; ++r) {
      const int b = a_.row_ptr[r], d = diagonal(r);
      std::rotate(a_.col.begin() + b, a_.col.begin() + d, a_.col.begin() + d + 1);
      std::rotate(a_.val.begin() + b, a_.val.begin() + d, a_.val.begin() + d + 1);
    }
  }
  ~DiagonalFirst() {
    // The diagonal goes back before the first column above it (rows are sorted).
    for (int r = 0; r < a_.rows; ++r) {
      const int b = a_.row_ptr[r], e = a_.row_ptr[r + 1];
      const int p = static_cast<int>(std::upper_bound(a_.col.begin() + b + 1, a_.col.begin() + e, r) - a_.col.begin());
      std::rotate(a_.col.begin() + b, a_.col.begin() + b + 1, a_.col.begin() + p);
      std::rotate(a_.val.begin() + b, a_.val.begin() + b + 1, a_.val.begin() + p);
    }
  }
  DiagonalFirst(const DiagonalFirst&) = delete;
  DiagonalFirst& operator=(const DiagonalFirst&) = delete;

 private:
  int diagonal(int r) const {
    for (int k = a_.row_ptr[r]; k < a_.row_ptr[r + 1]; ++k)
      if (a_.col[static_cast<std::size_t>(k)] == r) return k;
    return -1;
  }
  CsrMatrix& a_;
};

// One V-cycle's data. Level 0's pattern is the caller's matrix (row_ptr and
// col borrowed per solve, values copied in precision T); the coarser levels
// and the interpolation P_l (level l+1 -> l) and restriction R_l = P_l^T are
// copies of what BoomerAMG built, after which HYPRE's objects are freed.
namespace detail {
class AmgCycle {
 public:
  virtual ~AmgCycle() = default;
  virtual void setup(CsrMatrix& a) = 0;
  virtual void set_fine(const CsrMatrix& a) = 0;
  virtual void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) = 0;
  virtual int levels() const = 0;
};
}  // namespace detail

namespace {

template <class T>
struct Level {
  int n = 0;
  const int* rp = nullptr;  // matrix pattern: own_rp/own_ci, or level 0's caller's
  const int* ci = nullptr;
  std::vector<int> own_rp, own_ci;
  std::vector<T> v;
  std::vector<T> inv_d;  // 1 / (a_ii + sum of |a_ij| over other threads' rows)
  int inv_d_threads = 0;
  Csr<T> p, r;  // to the next coarser level (absent on the coarsest)
  std::vector<T> x, b, res, snapshot;
};

template <class T>
class CycleImpl final : public detail::AmgCycle {
 public:
  int levels() const override { return static_cast<int>(levels_.size()); }

  void setup(CsrMatrix& a) override {
    start_hypre_once();
    const int n = a.rows;
    const int nnz = a.row_ptr[static_cast<std::size_t>(n)];
    // BoomerAMG reads the fine matrix where it is, in a ParCSR wrapper that
    // borrows its arrays: a copy of it was the largest allocation of a large
    // run (HYPRE's IJ interface held two while it assembled). HYPRE wants
    // each row's diagonal first; the rows are put so for the setup and back
    // after it.
    const DiagonalFirst rows_for_hypre(a);
    HYPRE_BigInt starts[2] = {0, n};
    hypre_ParCSRMatrix* pa = hypre_ParCSRMatrixCreate(MPI_COMM_SELF, n, n, starts, starts, 0, nnz, 0);
    hypre_CSRMatrix* diag = hypre_ParCSRMatrixDiag(pa);
    hypre_CSRMatrixI(diag) = a.row_ptr.data();
    hypre_CSRMatrixJ(diag) = a.col.data();
    hypre_CSRMatrixData(diag) = a.val.data();
    hypre_CSRMatrixOwnsData(diag) = 0;
    hypre_CSRMatrixInitialize(hypre_ParCSRMatrixOffd(pa));
    hypre_ParCSRMatrixSetNumNonzeros(pa);
    HYPRE_ParVector pb = nullptr, px = nullptr;
    HYPRE_ParVectorCreate(MPI_COMM_SELF, n, nullptr, &pb);
    HYPRE_ParVectorInitialize(pb);
    HYPRE_ParVectorCreate(MPI_COMM_SELF, n, nullptr, &px);
    HYPRE_ParVectorInitialize(px);

    HYPRE_Solver amg = nullptr;
    HYPRE_BoomerAMGCreate(&amg);
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    HYPRE_BoomerAMGSetCoarsenType(amg, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(amg, 6);    // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
    HYPRE_BoomerAMGSetAggNumLevels(amg, 1);  // aggressive coarsening on the first level
    HYPRE_BoomerAMGSetStrongThreshold(amg, 0.25);
    HYPRE_BoomerAMGSetMaxCoarseSize(amg, 64);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    const HYPRE_Int err = HYPRE_BoomerAMGSetup(amg, reinterpret_cast<HYPRE_ParCSRMatrix>(pa), pb, px);

    levels_.clear();
    if (err == 0) {
      auto* data = reinterpret_cast<hypre_ParAMGData*>(amg);
      const int nl = hypre_ParAMGDataNumLevels(data);
      hypre_ParCSRMatrix** A = hypre_ParAMGDataAArray(data);
      hypre_ParCSRMatrix** P = hypre_ParAMGDataPArray(data);
      levels_.resize(static_cast<std::size_t>(nl));
      for (int l = 0; l < nl; ++l) {
        auto& L = levels_[static_cast<std::size_t>(l)];
        if (l > 0) {
          Csr<T> c = copy_diag_block<T>(A[l]);
          L.n = c.rows;
          L.own_rp = std::move(c.rp);
          L.own_ci = std::move(c.ci);
          L.v = std::move(c.v);
          L.rp = L.own_rp.data();
          L.ci = L.own_ci.data();
        } else {
          L.n = n;
        }
        if (l + 1 < nl) {
          L.p = copy_diag_block<T>(P[l]);
          L.r = transpose(L.p);
        }
        L.x.assign(static_cast<std::size_t>(L.n), T(0));
        L.b.assign(static_cast<std::size_t>(L.n), T(0));
        L.res.assign(static_cast<std::size_t>(L.n), T(0));
        L.inv_d_threads = 0;
      }
    }
    HYPRE_BoomerAMGDestroy(amg);
    HYPRE_ParVectorDestroy(pb);
    HYPRE_ParVectorDestroy(px);
    // (the borrowed arrays are not HYPRE's to free)
    hypre_CSRMatrixI(diag) = nullptr;
    hypre_CSRMatrixJ(diag) = nullptr;
    hypre_CSRMatrixData(diag) = nullptr;
    hypre_ParCSRMatrixDestroy(pa);
    if (err != 0 || levels_.empty()) throw std::runtime_error("AMG_PCG: BoomerAMG setup failed");
    factor_coarsest();
  }

  void set_fine(const CsrMatrix& a) override {
    auto& L = levels_.front();
    L.rp = a.row_ptr.data();
    L.ci = a.col.data();
    L.v.resize(a.val.size());
    const std::size_t nnz = a.val.size();
    parallel_for(nnz, [&](std::size_t k) { L.v[k] = static_cast<T>(a.val[k]); });
    compute_inv_d(L);
    if (levels_.size() == 1) factor_coarsest();
    for (std::size_t l = 1; l < levels_.size(); ++l)
      if (levels_[l].inv_d_threads != threads_for(static_cast<std::size_t>(levels_[l].n))) compute_inv_d(levels_[l]);
  }

  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) override {
    auto& L = levels_.front();
    const int n = L.n;
    parallel_for(n, [&](int i) { L.b[static_cast<std::size_t>(i)] = static_cast<T>(r[i]); });
    cycle(0);
    z.resize(n);
    parallel_for(n, [&](int i) { z[i] = static_cast<double>(L.x[static_cast<std::size_t>(i)]); });
  }

 private:
  std::vector<Level<T>> levels_;
  Eigen::LDLT<Eigen::MatrixXd> coarse_;
  bool coarse_dense_ = false;

  void factor_coarsest() {
    auto& L = levels_.back();
    coarse_dense_ = L.n <= 1500 && levels_.size() > 1;
    if (!coarse_dense_) {
      if (levels_.size() > 1) compute_inv_d(L);
      return;
    }
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(L.n, L.n);
    for (int i = 0; i < L.n; ++i)
      for (int k = L.rp[i]; k < L.rp[i + 1]; ++k) m(i, L.ci[k]) = static_cast<double>(L.v[static_cast<std::size_t>(k)]);
    coarse_.compute(m);
  }

  // The l1 diagonal: a_ii plus |a_ij| over the columns another thread's
  // sweep owns, so that the hybrid sweep stays convergent.
  void compute_inv_d(Level<T>& L) {
    const int n = L.n;
    const int threads = threads_for(static_cast<std::size_t>(n));
    L.inv_d.resize(static_cast<std::size_t>(n));
    parallel_region(threads, [&] {
      const int nt = omp_get_num_threads(), t = omp_get_thread_num();
      const int lo = chunk_begin(n, t, nt), hi = chunk_begin(n, t + 1, nt);
      for (int i = lo; i < hi; ++i) {
        double d = 0.0, off = 0.0;
        for (int k = L.rp[i]; k < L.rp[i + 1]; ++k) {
          const int j = L.ci[k];
          const double a = static_cast<double>(L.v[static_cast<std::size_t>(k)]);
          if (j == i) d += a;
          else if (j < lo || j >= hi) off += std::abs(a);
        }
        d += off;
        L.inv_d[static_cast<std::size_t>(i)] = d > 0.0 ? static_cast<T>(1.0 / d) : T(0);
      }
    });
    L.inv_d_threads = threads;
  }

  // One hybrid Gauss-Seidel sweep: each thread sweeps its own rows with the
  // newest values of its rows and, for other threads' rows, the values
  // before the sweep (zero when starting from x = 0).
  template <bool zero_guess, bool forward>
  void sweep(Level<T>& L) {
    const int n = L.n;
    const int threads = threads_for(static_cast<std::size_t>(n));
    if (!zero_guess && threads > 1) L.snapshot.resize(static_cast<std::size_t>(n));
    parallel_region(threads, [&] {
      const int nt = omp_get_num_threads(), t = omp_get_thread_num();
      const int lo = chunk_begin(n, t, nt), hi = chunk_begin(n, t + 1, nt);
      T* x = L.x.data();
      const T* xs = nt > 1 && !zero_guess ? L.snapshot.data() : x;
      if (zero_guess) {
        for (int i = lo; i < hi; ++i) x[i] = T(0);
      } else if (nt > 1) {
        for (int i = lo; i < hi; ++i) L.snapshot[static_cast<std::size_t>(i)] = x[i];
#pragma omp barrier
      }
      const int* rp = L.rp;
      const int* ci = L.ci;
      const T* v = L.v.data();
      const T* b = L.b.data();
      const T* inv_d = L.inv_d.data();
      auto relax = [&](int i) {
        T s = b[i];
        for (int k = rp[i]; k < rp[i + 1]; ++k) {
          const int j = ci[k];
          if (j >= lo && j < hi) s -= v[k] * x[j];
          else if (!zero_guess) s -= v[k] * xs[j];
        }
        x[i] += s * inv_d[i];
      };
      if (forward) {
        for (int i = lo; i < hi; ++i) relax(i);
      } else {
        for (int i = hi - 1; i >= lo; --i) relax(i);
      }
    });
  }

  void cycle(std::size_t l) {
    auto& L = levels_[l];
    const int n = L.n;
    if (l + 1 == levels_.size()) {
      if (coarse_dense_) {
        Eigen::VectorXd b(n);
        for (int i = 0; i < n; ++i) b[i] = static_cast<double>(L.b[static_cast<std::size_t>(i)]);
        const Eigen::VectorXd x = coarse_.solve(b);
        for (int i = 0; i < n; ++i) L.x[static_cast<std::size_t>(i)] = static_cast<T>(x[i]);
      } else {
        sweep<true, true>(L);
        sweep<false, false>(L);
        sweep<false, true>(L);
        sweep<false, false>(L);
      }
      return;
    }
    sweep<true, true>(L);
    // res = b - A x
    parallel_for(n, [&](int i) {
      T s = L.b[static_cast<std::size_t>(i)];
      for (int k = L.rp[i]; k < L.rp[i + 1]; ++k) s -= L.v[static_cast<std::size_t>(k)] * L.x[static_cast<std::size_t>(L.ci[k])];
      L.res[static_cast<std::size_t>(i)] = s;
    });
    auto& C = levels_[l + 1];
    parallel_for(C.n, [&](int i) {
      T s = T(0);
      for (int k = L.r.rp[static_cast<std::size_t>(i)]; k < L.r.rp[static_cast<std::size_t>(i) + 1]; ++k)
        s += L.r.v[static_cast<std::size_t>(k)] * L.res[static_cast<std::size_t>(L.r.ci[static_cast<std::size_t>(k)])];
      C.b[static_cast<std::size_t>(i)] = s;
    });
    cycle(l + 1);
    parallel_for(n, [&](int i) {
      T s = T(0);
      for (int k = L.p.rp[static_cast<std::size_t>(i)]; k < L.p.rp[static_cast<std::size_t>(i) + 1]; ++k)
        s += L.p.v[static_cast<std::size_t>(k)] * C.x[static_cast<std::size_t>(L.p.ci[static_cast<std::size_t>(k)])];
      L.x[static_cast<std::size_t>(i)] += s;
    });
    sweep<false, false>(L);
  }
};

}  // namespace

AmgPcgSolver::AmgPcgSolver(double tolerance, int max_iterations, bool single_precision)
    : tol_(tolerance), max_it_(max_iterations), single_(single_precision) {}

AmgPcgSolver::~AmgPcgSolver() = default;

int AmgPcgSolver::levels() const { return cycle_ ? cycle_->levels() : 0; }

SolveStats AmgPcgSolver::solve(CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  SolveStats stats;
  const int n = a.rows;
  if (n == 0) {
    x.resize(0);
    return stats;
  }
  if (x.size() != n) x.setZero(n);
  const double nb = b.norm();
  if (nb == 0.0) {
    x.setZero();
    return stats;
  }
  auto run_cg = [&](int& it) {
    a.multiply(x, q_);
    r_.resize(n);
    double rr = parallel_sum(n, [&](int i) {
      r_[i] = b[i] - q_[i];
      return r_[i] * r_[i];
    });
    cycle_->apply(r_, z_);
    d_ = z_;
    double rz = r_.dot(z_);
    it = 0;
    while (std::sqrt(rr) > tol_ * nb && it < max_it_) {
      q_.resize(n);
      const double dq = parallel_sum(n, [&](int i) {
        double s = 0.0;
        for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k) s += a.val[k] * d_[a.col[k]];
        q_[i] = s;
        return d_[i] * s;
      });
      const double alpha = rz / dq;
      rr = parallel_sum(n, [&](int i) {
        x[i] += alpha * d_[i];
        r_[i] -= alpha * q_[i];
        return r_[i] * r_[i];
      });
      ++it;
      if (!(std::sqrt(rr) > tol_ * nb)) break;
      cycle_->apply(r_, z_);
      double rz_new = 0.0, zq = 0.0;
      parallel_region(threads_for(static_cast<std::size_t>(n)), [&] {
#pragma omp for schedule(static) reduction(+ : rz_new, zq)
        for (int i = 0; i < n; ++i) {
          rz_new += r_[i] * z_[i];
          zq += z_[i] * q_[i];
        }
      });
      // Polak-Ribiere: beta = z_new . (r_new - r_old) / rz_old, r_new - r_old = -alpha q.
      const double beta = -alpha * zq / rz;
      rz = rz_new;
      parallel_for(n, [&](int i) { d_[i] = z_[i] + beta * d_[i]; });
    }
    return std::sqrt(rr);
  };

  auto do_setup = [&] {
    if (single_) cycle_ = std::make_unique<CycleImpl<float>>();
    else cycle_ = std::make_unique<CycleImpl<double>>();
    cycle_->setup(a);
    ++setups_;
    numbering_ = a.numbering;
    rows_ = n;
    rebuild_ = false;
    iterations_after_setup_ = -1;
    stats.setup = true;
  };
  if (!cycle_ || rebuild_ || a.numbering != numbering_ || a.rows != rows_) do_setup();
  cycle_->set_fine(a);
  if (!stats.setup) x_start_ = x;
  int it = 0;
  double rn = run_cg(it);
  if (!(rn <= tol_ * nb) && !stats.setup) {
    // An aged hierarchy that no longer converges: set up afresh and retry.
    x = x_start_;
    do_setup();
    cycle_->set_fine(a);
    int again = 0;
    rn = run_cg(again);
    it += again;
  }
  if (iterations_after_setup_ < 0) iterations_after_setup_ = it;
  else if (it > 1.5 * iterations_after_setup_ && it > iterations_after_setup_ + 4) rebuild_ = true;
  stats.iterations = it;
  stats.residual = relative_residual(a, b, x);
  stats.converged = rn <= tol_ * nb * 1.0000001 || stats.residual <= tol_;
  if (!stats.converged)
    stats.message = "AMG_PCG: no convergence in " + std::to_string(it) + " iterations (residual " +
                    std::to_string(stats.residual) + ")";
  return stats;
}

}  // namespace smps
