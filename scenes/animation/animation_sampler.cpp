#include "scenes/animation/animation_sampler.h"

#include <algorithm>
#include <cmath>

namespace bvh::scenes::anim {
namespace {

void normalise(std::vector<double>& q) {
    double n = 0;
    for (double v : q) n += v * v;
    n = std::sqrt(n);
    if (n > 0)
        for (double& v : q) v /= n;
}

// Shortest-arc slerp of two unit quaternions; nearly parallel ones are lerped
// (the sine in the denominator would lose all precision there).
std::vector<double> slerp(const double* a, const double* b, double u) {
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    const double sign = dot < 0 ? -1.0 : 1.0;
    dot *= sign;
    double wa = 1.0 - u, wb = u;
    // 1 - 1e-9: below it the angle is large enough for sin() to be exact to ~1e-9.
    if (dot < 1.0 - 1e-9) {
        const double theta = std::acos(std::min(dot, 1.0));
        wa = std::sin((1.0 - u) * theta) / std::sin(theta);
        wb = std::sin(u * theta) / std::sin(theta);
    }
    std::vector<double> q(4);
    for (int c = 0; c < 4; ++c) q[c] = wa * a[c] + sign * wb * b[c];
    normalise(q);
    return q;
}

}  // namespace

Interpolation parse_interpolation(const std::string& name, bool* known) {
    *known = true;
    if (name == "STEP") return Interpolation::step;
    if (name == "CUBICSPLINE") return Interpolation::cubic_spline;
    *known = name == "LINEAR" || name.empty();  // glTF's default is LINEAR
    return Interpolation::linear;
}

std::string sampler_problem(const Sampler& s) {
    if (s.times.empty()) return "no keyframes (input accessor is empty)";
    for (std::size_t k = 0; k < s.times.size(); ++k) {
        if (!std::isfinite(s.times[k])) return "input time " + std::to_string(k) + " is not finite";
        if (k > 0 && !(s.times[k] > s.times[k - 1]))
            return "input times not strictly increasing at keyframe " + std::to_string(k) + " (" +
                   std::to_string(s.times[k - 1]) + " then " + std::to_string(s.times[k]) + ")";
    }
    const std::size_t per = s.interpolation == Interpolation::cubic_spline ? 3 * s.width : s.width;
    if (s.values.size() != s.times.size() * per)
        return "output has " + std::to_string(per ? s.values.size() / per : 0) + " keyframes of " +
               std::to_string(per) + " values for " + std::to_string(s.times.size()) + " input times" +
               (s.interpolation == Interpolation::cubic_spline ? " (CUBICSPLINE needs 3 per time)" : "");
    for (std::size_t i = 0; i < s.values.size(); ++i)
        if (!std::isfinite(s.values[i])) return "output value " + std::to_string(i) + " is not finite";
    return {};
}

std::vector<double> sample(const Sampler& s, double t) {
    const std::size_t w = s.width, n = s.times.size();
    const bool cubic = s.interpolation == Interpolation::cubic_spline;
    const std::size_t per = cubic ? 3 * w : w, at = cubic ? w : 0;  // the value inside a keyframe
    auto value = [&](std::size_t k) { return s.values.data() + k * per + at; };
    std::vector<double> out(w);
    auto copy = [&](std::size_t k) {
        std::copy(value(k), value(k) + w, out.begin());
        return out;
    };
    if (n == 1 || t <= s.times.front()) return copy(0);
    if (t >= s.times.back()) return copy(n - 1);
    // The keyframe interval [k, k + 1) holding t.
    const std::size_t k = std::size_t(std::upper_bound(s.times.begin(), s.times.end(), t) - s.times.begin()) - 1;
    const double td = s.times[k + 1] - s.times[k], u = (t - s.times[k]) / td;
    switch (s.interpolation) {
        case Interpolation::step: return copy(k);
        case Interpolation::linear:
            if (s.rotation) return slerp(value(k), value(k + 1), u);
            for (std::size_t c = 0; c < w; ++c) out[c] = (1 - u) * value(k)[c] + u * value(k + 1)[c];
            return out;
        case Interpolation::cubic_spline: {
            // glTF 2.0 Appendix C: Hermite with tangents scaled by the interval.
            const double u2 = u * u, u3 = u2 * u;
            const double* b = s.values.data() + k * per + 2 * w;  // out-tangent of k
            const double* a = s.values.data() + (k + 1) * per;    // in-tangent of k + 1
            for (std::size_t c = 0; c < w; ++c)
                out[c] = (2 * u3 - 3 * u2 + 1) * value(k)[c] + td * (u3 - 2 * u2 + u) * b[c] +
                         (-2 * u3 + 3 * u2) * value(k + 1)[c] + td * (u3 - u2) * a[c];
            if (s.rotation) normalise(out);
            return out;
        }
    }
    return out;
}

}  // namespace bvh::scenes::anim
