#pragma once
// Internal to the gust RMS files: turns an output covariance and rate variances into
// OutputStatistics (rms, A-bar, N0) and the correlation matrix.

#include <functional>

#include "asekit/analysis/gust_rms.hpp"

namespace ase {

void fill_statistics(MethodResult& r, const GustPlant& plant, const Matrix& covariance,
                     const Vector& rate_variance, double sigma_w);

/// The frequency path with the eigenvalues of plant.A already known (break points).
MethodResult frequency_path(const GustPlant& plant, const Turbulence& turbulence,
                            const GustOptions& options, const ComplexVector& eigenvalues);

/// h(jw), one entry per output.
using GustFrequencyResponse = std::function<Eigen::VectorXcd(double omega)>;

/// The same with h(jw) from `response` (the modal form of gust_variants.cpp) instead of the
/// Hessenberg form.
MethodResult frequency_path(const GustPlant& plant, const Turbulence& turbulence,
                            const GustOptions& options, const ComplexVector& eigenvalues,
                            const GustFrequencyResponse& response);

}  // namespace ase
