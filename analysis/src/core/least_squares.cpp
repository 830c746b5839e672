#include "core/least_squares.hpp"

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <memory>

namespace splitbottom::detail {
namespace {

struct Callbacks {
  const LeastSquaresProblem *problem;
  std::vector<double> p, f, J; // scratch, reused across calls
};

void copy_in(const gsl_vector *x, std::vector<double> &p)
{
  p.resize(x->size);
  for (std::size_t j = 0; j < x->size; ++j) p[j] = gsl_vector_get(x, j);
}

bool all_finite(const std::vector<double> &v)
{
  for (double e : v)
    if (!std::isfinite(e)) return false;
  return true;
}

int eval_f(const gsl_vector *x, void *data, gsl_vector *f)
{
  auto &cb = *static_cast<Callbacks *>(data);
  copy_in(x, cb.p);
  cb.f.assign(cb.problem->n_residuals, 0.0);
  if (!cb.problem->residuals(cb.p, cb.f) || !all_finite(cb.f)) return GSL_EDOM;
  for (std::size_t i = 0; i < cb.f.size(); ++i) gsl_vector_set(f, i, cb.f[i]);
  return GSL_SUCCESS;
}

int eval_df(const gsl_vector *x, void *data, gsl_matrix *J)
{
  auto &cb = *static_cast<Callbacks *>(data);
  copy_in(x, cb.p);
  const std::size_t n = cb.problem->n_residuals, m = cb.problem->n_params;
  cb.J.assign(n * m, 0.0);
  if (!cb.problem->jacobian(cb.p, cb.J) || !all_finite(cb.J)) return GSL_EDOM;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) gsl_matrix_set(J, i, j, cb.J[i * m + j]);
  return GSL_SUCCESS;
}

struct WorkspaceDeleter {
  void operator()(gsl_multifit_nlinear_workspace *w) const { gsl_multifit_nlinear_free(w); }
};
struct MatrixDeleter {
  void operator()(gsl_matrix *m) const { gsl_matrix_free(m); }
};
struct VectorDeleter {
  void operator()(gsl_vector *v) const { gsl_vector_free(v); }
};

// Tolerances on the scaled step and gradient; tight because the fits are tiny and cheap.
constexpr double kXtol = 1e-10;
constexpr double kGtol = 1e-10;
constexpr double kFtol = 0.0;
// Looser test applied when the solver reports it can make no further progress: at the numerical
// optimum that is expected, elsewhere it is a failure.
constexpr double kStalledGtol = 1e-6;

} // namespace

ScopedGslErrorsAsStatus::ScopedGslErrorsAsStatus() : previous_(gsl_set_error_handler_off()) {}
ScopedGslErrorsAsStatus::~ScopedGslErrorsAsStatus()
{
  gsl_set_error_handler(previous_);
}

LeastSquaresSolution solve_least_squares(const LeastSquaresProblem &problem,
                                         const std::vector<double> &start, int max_iterations)
{
  LeastSquaresSolution out;
  const std::size_t n = problem.n_residuals, m = problem.n_params;
  if (m == 0 || n < m || start.size() != m) {
    out.failure = "internal: inconsistent problem size";
    return out;
  }
  ScopedGslErrorsAsStatus guard;

  Callbacks cb{&problem, {}, {}, {}};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = eval_f;
  fdf.df = eval_df;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = m;
  fdf.params = &cb;

  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceDeleter> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, m));
  std::unique_ptr<gsl_vector, VectorDeleter> x0(gsl_vector_alloc(m));
  if (!w || !x0) {
    out.failure = "could not allocate the GSL workspace";
    return out;
  }
  for (std::size_t j = 0; j < m; ++j) gsl_vector_set(x0.get(), j, start[j]);

  int status = gsl_multifit_nlinear_init(x0.get(), &fdf, w.get());
  if (status != GSL_SUCCESS) {
    out.failure =
        fmt::format("model cannot be evaluated at the initial guess ({})", gsl_strerror(status));
    return out;
  }

  bool converged = false;
  int iter = 0;
  while (iter < max_iterations) {
    ++iter;
    status = gsl_multifit_nlinear_iterate(w.get());
    int info = 0;
    if (status == GSL_ENOPROG) {
      converged =
          gsl_multifit_nlinear_test(kXtol, kStalledGtol, kFtol, &info, w.get()) == GSL_SUCCESS;
      if (!converged) out.failure = "the minimiser stalled away from a minimum";
      break;
    }
    if (status != GSL_SUCCESS) {
      out.failure = fmt::format("the minimiser failed ({})", gsl_strerror(status));
      break;
    }
    if (gsl_multifit_nlinear_test(kXtol, kGtol, kFtol, &info, w.get()) == GSL_SUCCESS) {
      converged = true;
      break;
    }
  }
  out.iterations = iter;
  if (!converged) {
    if (out.failure.empty())
      out.failure = fmt::format("no convergence within {} iterations", max_iterations);
    return out;
  }

  copy_in(gsl_multifit_nlinear_position(w.get()), out.params);
  if (!all_finite(out.params)) {
    out.failure = "the minimiser produced non-finite parameters";
    return out;
  }

  // Re-evaluate at the optimum rather than trusting the workspace's last state.
  std::vector<double> f(n), J(n * m);
  if (!problem.residuals(out.params, f) || !problem.jacobian(out.params, J) || !all_finite(f) ||
      !all_finite(J)) {
    out.failure = "the model is not finite at the fitted parameters";
    return out;
  }
  out.chi2 = 0.0;
  for (double fi : f) out.chi2 += fi * fi;

  std::unique_ptr<gsl_matrix, MatrixDeleter> jac(gsl_matrix_alloc(n, m));
  std::unique_ptr<gsl_matrix, MatrixDeleter> cov(gsl_matrix_alloc(m, m));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) gsl_matrix_set(jac.get(), i, j, J[i * m + j]);
  // epsrel = 0: keep every column, so a parameter the data cannot fix shows up as a zero or
  // non-finite variance instead of being silently dropped.
  if (gsl_multifit_nlinear_covar(jac.get(), 0.0, cov.get()) != GSL_SUCCESS) {
    out.failure = "could not compute the covariance matrix";
    return out;
  }
  out.covariance.resize(m * m);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < m; ++j) out.covariance[i * m + j] = gsl_matrix_get(cov.get(), i, j);
  out.converged = true;
  return out;
}

FitResult make_fit_result(const std::vector<std::string> &names,
                          const LeastSquaresSolution &solution, std::size_t n_points,
                          SigmaScale scale)
{
  if (!solution.converged) return FitResult::failure(FitStatus::no_convergence, solution.failure);
  const std::size_t m = names.size();
  if (solution.params.size() != m || solution.covariance.size() != m * m)
    return FitResult::failure(FitStatus::no_convergence, "internal: parameter count mismatch");

  FitResult r;
  r.status = FitStatus::ok;
  r.chi2 = solution.chi2;
  r.dof = static_cast<int>(n_points) - static_cast<int>(m);
  r.sigma_scale = scale;
  r.iterations = solution.iterations;
  const double factor = (scale == SigmaScale::relative && r.dof > 0) ? solution.chi2 / r.dof : 1.0;
  r.covariance = solution.covariance;
  for (double &c : r.covariance) c *= factor;

  for (std::size_t j = 0; j < m; ++j) {
    const double raw_variance = solution.covariance[j * m + j];
    if (!std::isfinite(raw_variance) || raw_variance <= 0.0)
      return FitResult::failure(
          FitStatus::no_convergence,
          fmt::format("the data do not determine parameter {} (singular covariance)", names[j]));
    const double var = r.covariance[j * m + j];
    r.parameters.push_back({names[j], solution.params[j], std::sqrt(var)});
  }
  for (double c : r.covariance)
    if (!std::isfinite(c))
      return FitResult::failure(FitStatus::no_convergence, "non-finite covariance");
  return r;
}

} // namespace splitbottom::detail
