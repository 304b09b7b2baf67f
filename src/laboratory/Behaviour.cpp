#include "laboratory/Behaviour.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lab
{
// ---------------------------------------------------------------- behaviour

const char* nameOf(Behaviour b)
{
    switch (b)
    {
        case Behaviour::loose: return "loose";
        case Behaviour::medium: return "medium";
        case Behaviour::dense: return "dense";
    }
    return "unknown";
}

namespace
{
// The rule shared by both measures; `m` is u (undrained) or eps_v (drained).
struct Series
{
    std::vector<double> strain, m;
};

void checkHistory(const std::vector<TriaxialState>& h, const char* who)
{
    if (h.size() < 3) dem::fail(who, ": a history of at least 3 states is needed, got ", h.size());
    for (std::size_t k = 1; k < h.size(); ++k)
        if (!(h[k].axialStrain >= h[k - 1].axialStrain))
            dem::fail(who, ": the axial strain must not decrease along the history (state ", k, ")");
    if (!(h.back().axialStrain > h.front().axialStrain))
        dem::fail(who, ": the history spans no axial strain");
}

// Index of the maximum (the first one if several).
std::size_t argMax(const std::vector<double>& v)
{
    return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}

// The mean of v over the states in the last finalFraction of the strain
// range (at least the last state): a final value that a single noisy sample
// of a small specimen does not decide.
double finalValue(const std::vector<double>& strain, const std::vector<double>& v)
{
    const double from = strain.back() - classification::finalFraction*(strain.back() - strain.front());
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t k = v.size(); k-- > 0 && (strain[k] >= from || n == 0);)
    {
        sum += v[k];
        ++n;
    }
    return sum/static_cast<double>(n);
}

// "Rises to its maximum near the end": the peak lies in the last
// lateFraction of the strain range, or the final value keeps keptFraction of it.
bool risesToEnd(const Series& s, double noise)
{
    const std::size_t k = argMax(s.m);
    const double mMax = s.m[k], mFinal = finalValue(s.strain, s.m);
    if (!(mMax > noise)) return false;
    const double e0 = s.strain.front(), e1 = s.strain.back();
    return s.strain[k] >= e0 + (1.0 - classification::lateFraction)*(e1 - e0)
        || mFinal >= classification::keptFraction*mMax;
}

// The largest strain at which m exceeds the noise level (-inf if never).
double lastPositiveStrain(const Series& s, double noise)
{
    double last = -1.0;
    for (std::size_t k = 0; k < s.m.size(); ++k)
        if (s.m[k] > noise) last = s.strain[k];
    return last;
}

double initialEffectiveStress(const std::vector<TriaxialState>& history, const char* who)
{
    const double p0 = history.front().pEff;
    if (!(p0 > 0.0)) dem::fail(who, ": the initial effective mean stress must be positive, got ", p0);
    return p0;
}

Series porePressureSeries(const std::vector<TriaxialState>& history)
{
    Series s;
    for (const auto& st : history)
    {
        s.strain.push_back(st.axialStrain - history.front().axialStrain);
        s.m.push_back(st.porePressure);
    }
    return s;
}

// t averaged over the states within smoothingStrain/2 of each state's strain
// (prefix sums; the strain does not decrease along the history).
std::vector<double> smoothedDeviator(const std::vector<TriaxialState>& history, const Series& s)
{
    const std::size_t n = history.size();
    std::vector<double> prefix(n + 1, 0.0), smooth(n);
    for (std::size_t k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + history[k].t;
    const double half = 0.5*classification::smoothingStrain;
    std::size_t lo = 0, hi = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        while (s.strain[lo] < s.strain[k] - half) ++lo;
        while (hi < n && s.strain[hi] <= s.strain[k] + half) ++hi;
        smooth[k] = (prefix[hi] - prefix[lo])/static_cast<double>(hi - lo);
    }
    return smooth;
}

UndrainedFeatures featuresOf(const std::vector<TriaxialState>& history, const Series& s, double noise)
{
    UndrainedFeatures f;
    f.positiveUntil = lastPositiveStrain(s, noise);
    const std::vector<double> t = smoothedDeviator(history, s);
    double runMax = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < t.size() && s.strain[k] <= f.positiveUntil; ++k)
    {
        runMax = std::max(runMax, t[k]);
        const double fall = runMax - t[k];
        if (runMax > 0.0 && fall > noise) f.softening = std::max(f.softening, fall/runMax);
    }
    return f;
}
}

UndrainedFeatures undrainedFeatures(const std::vector<TriaxialState>& history)
{
    checkHistory(history, "undrainedFeatures");
    const double noise = classification::noiseFraction*initialEffectiveStress(history, "undrainedFeatures");
    return featuresOf(history, porePressureSeries(history), noise);
}

double finalMean(const std::vector<TriaxialState>& history, double TriaxialState::*quantity)
{
    checkHistory(history, "finalMean");
    std::vector<double> strain, v;
    for (const auto& st : history)
    {
        strain.push_back(st.axialStrain - history.front().axialStrain);
        v.push_back(st.*quantity);
    }
    return finalValue(strain, v);
}

Behaviour classify(const std::vector<TriaxialState>& history)
{
    checkHistory(history, "classify");
    bool anyU = false;
    for (const auto& s : history) anyU = anyU || s.porePressure != 0.0;
    if (!anyU) return classifyDrained(history);

    const double p0 = initialEffectiveStress(history, "classify");
    const double noise = classification::noiseFraction*p0;
    const Series s = porePressureSeries(history);
    const double pFinal = finalMean(history, &TriaxialState::pEff);
    if (risesToEnd(s, noise) && pFinal < classification::liquefiedFraction*p0) return Behaviour::loose;
    if (finalValue(s.strain, s.m) < 0.0
        && featuresOf(history, s, noise).softening <= classification::softeningFraction)
        return Behaviour::dense;
    return Behaviour::medium;
}

Behaviour classifyDrained(const std::vector<TriaxialState>& history)
{
    checkHistory(history, "classifyDrained");
    Series s;
    double scale = 0.0;
    for (const auto& st : history)
    {
        s.strain.push_back(st.axialStrain - history.front().axialStrain);
        s.m.push_back(st.volumetricStrain - history.front().volumetricStrain);
        scale = std::max(scale, std::abs(s.m.back()));
    }
    // Contraction that ends near its maximum: the drained image of a
    // monotonic pore-pressure rise.
    const double noise = classification::noiseFraction*scale;
    if (risesToEnd(s, noise)) return Behaviour::loose;
    if (finalValue(s.strain, s.m) < 0.0) return Behaviour::dense;
    return Behaviour::medium;
}
}
