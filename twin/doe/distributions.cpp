#include "twin/doe/distributions.h"

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace seedtwin::doe {

namespace {

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

bool validDof(double dof) {
  return std::isfinite(dof) && dof > 0.0;
}

bool validProbability(double probability) {
  return probability > 0.0 && probability < 1.0;
}

} // namespace

double fUpperTailProbability(double f, double dof1, double dof2) {
  if (std::isnan(f) || !validDof(dof1) || !validDof(dof2))
    return kUndefined;
  if (f <= 0.0)
    return 1.0;
  if (std::isinf(f))
    return 0.0;
  return boost::math::cdf(boost::math::complement(boost::math::fisher_f(dof1, dof2), f));
}

double fQuantile(double probability, double dof1, double dof2) {
  if (!validProbability(probability) || !validDof(dof1) || !validDof(dof2))
    return kUndefined;
  return boost::math::quantile(boost::math::fisher_f(dof1, dof2), probability);
}

double tTwoSidedProbability(double t, double dof) {
  if (std::isnan(t) || !validDof(dof))
    return kUndefined;
  if (std::isinf(t))
    return 0.0;
  return 2.0 * boost::math::cdf(boost::math::complement(boost::math::students_t(dof), std::abs(t)));
}

double tQuantile(double probability, double dof) {
  if (!validProbability(probability) || !validDof(dof))
    return kUndefined;
  return boost::math::quantile(boost::math::students_t(dof), probability);
}

} // namespace seedtwin::doe
