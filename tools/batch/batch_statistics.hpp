#pragma once
#include <utility>
#include <vector>

namespace starfish::batch {

// A success rate's 95 % interval (Wilson's score interval, z = 1.96): sound for small counts and
// for rates near 0 or 1, where the normal approximation gives intervals outside [0, 1].
std::pair<double, double> wilsonInterval(int successes, int trials, double z = 1.959964);

// McNemar's test on paired outcomes, exact: the two-sided binomial p-value of `only_a` against
// `only_b`, the pairs where only A, or only B, succeeded (the pairs that agree say nothing).
double mcnemarExactP(int only_a, int only_b);

// The q-quantile (0..1) of `values` by linear interpolation; NaN when there are none.
double quantile(std::vector<double> values, double q);

}  // namespace starfish::batch
