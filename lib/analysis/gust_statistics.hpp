#pragma once
// Internal to the gust RMS files: turns an output covariance and rate variances into
// OutputStatistics (rms, A-bar, N0) and the correlation matrix.

#include "analysis/gust_rms.hpp"

namespace ase::gust {

void fill_statistics(MethodResult& r, const GustPlant& plant, const Matrix& covariance,
                     const Vector& rate_variance, double sigma_w);

}  // namespace ase::gust
