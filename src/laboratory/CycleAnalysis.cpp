#include "laboratory/CycleAnalysis.hpp"
#include "dem/Error.hpp"
#include "dem/SphereGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace lab
{
double CycleRecord::shearModulus() const
{
    const double da = doubleAmplitudeStrain();
    return da > 0.0 ? (qMax - qMin)/(3.0*da) : 0.0;
}

double CycleRecord::dampingRatio() const
{
    // W_S = q_SA eps_SA / 2 = (qMax - qMin)(strainMax - strainMin)/8
    const double ws = 0.125*(qMax - qMin)*doubleAmplitudeStrain();
    return ws > 0.0 ? loopArea/(4.0*dem::pi*ws) : 0.0;
}

const char* nameOf(CyclicStop s)
{
    switch (s)
    {
        case CyclicStop::porePressureRatio: return "porePressureRatio";
        case CyclicStop::doubleAmplitudeStrain: return "doubleAmplitudeStrain";
        case CyclicStop::maxCycles: return "maxCycles";
        case CyclicStop::none: break;
    }
    return "none";
}

const char* nameOf(CyclicBehaviour b)
{
    switch (b)
    {
        case CyclicBehaviour::flowLiquefaction: return "flowLiquefaction";
        case CyclicBehaviour::cyclicMobility: return "cyclicMobility";
        case CyclicBehaviour::noLiquefaction: break;
    }
    return "noLiquefaction";
}

const char* cyclicBehaviourRule()
{
    return "noLiquefaction: stopped by maxCycles, or by doubleAmplitudeStrain with r_u < 0.8 throughout;"
           " liquefied: stopped by porePressureRatio, or by doubleAmplitudeStrain with r_u >= 0.8;"
           " flowLiquefaction: liquefied, the deviator collapsed in the last cycle (stress control: q - q0"
           " below half the target q* - q0 while |q* - q0| >= q_cyc/2; strain control: the cycle's peak"
           " |q - q0| below half the first cycle's) and its DA >= 2 x the previous cycle's;"
           " cyclicMobility: liquefied otherwise (Castro 1969, Robertson & Wride 1998, Yang & Sze 2011)";
}

CyclicBehaviour classifyCycles(const std::vector<CycleRecord>& cycles, CyclicStop stop, bool deviatorCollapsed)
{
    if (cycles.empty()) return CyclicBehaviour::noLiquefaction;
    double ruMax = 0.0;
    for (const CycleRecord& c : cycles) ruMax = std::max(ruMax, c.ruMax);
    const bool liquefied = stop == CyclicStop::porePressureRatio
                        || (stop == CyclicStop::doubleAmplitudeStrain && ruMax >= 0.8);
    if (!liquefied) return CyclicBehaviour::noLiquefaction;
    const double daPrev = cycles.size() > 1 ? cycles[cycles.size() - 2].doubleAmplitudeStrain() : 0.0;
    const bool runaway = cycles.back().doubleAmplitudeStrain() >= 2.0*daPrev;
    return deviatorCollapsed && runaway ? CyclicBehaviour::flowLiquefaction : CyclicBehaviour::cyclicMobility;
}

CycleAnalysis::CycleAnalysis(double startTime, double period, double sigma3Eff0)
    : startTime_(startTime), period_(period), sigma3Eff0_(sigma3Eff0)
{
    if (!(period_ > 0.0) || !std::isfinite(period_))
        dem::fail("CycleAnalysis: the period must be positive, got ", period_);
    if (!(sigma3Eff0_ > 0.0) || !std::isfinite(sigma3Eff0_))
        dem::fail("CycleAnalysis: the initial effective confining stress must be positive, got ", sigma3Eff0_);
    current_.index = 1;
    current_.startTime = startTime_;
    current_.endTime = startTime_;
}

void CycleAnalysis::include(const CycleSample& s)
{
    CycleRecord& c = current_;
    if (currentEmpty_)
    {
        c.qMax = c.qMin = s.q;
        c.strainMax = c.strainMin = s.axialStrain;
        c.uMax = s.porePressure;
        c.pEffMin = s.pEff;
        currentEmpty_ = false;
    }
    c.qMax = std::max(c.qMax, s.q);
    c.qMin = std::min(c.qMin, s.q);
    c.strainMax = std::max(c.strainMax, s.axialStrain);
    c.strainMin = std::min(c.strainMin, s.axialStrain);
    c.uMax = std::max(c.uMax, s.porePressure);
    c.ruMax = c.uMax/sigma3Eff0_;
    c.pEffMin = std::min(c.pEffMin, s.pEff);
    c.endTime = s.time;
}

void CycleAnalysis::segment(const CycleSample& a, const CycleSample& b)
{
    current_.loopArea += 0.5*(a.q + b.q)*(b.axialStrain - a.axialStrain);
}

void CycleAnalysis::closeCycle(const CycleSample& boundary)
{
    include(boundary);
    current_.complete = true;
    current_.endTime = boundary.time;
    done_.push_back(current_);
    const std::size_t next = current_.index + 1;
    current_ = CycleRecord{};
    current_.index = next;
    current_.startTime = boundary.time;
    currentEmpty_ = true;
    include(boundary);
}

void CycleAnalysis::add(const CycleSample& s)
{
    if (!hasLast_)
    {
        // The first sample opens the cycle it falls in (before t0: cycle 1)
        while (s.time >= cycleEnd()) ++current_.index;
        current_.startTime = startTime_ + double(current_.index - 1)*period_;
        include(s);
        last_ = s;
        hasLast_ = true;
        return;
    }
    if (s.time < last_.time)
        dem::fail("CycleAnalysis: samples must be in time order, got t = ", s.time, " after ", last_.time);
    CycleSample a = last_;
    // Split at every period boundary that (a, s] crosses
    while (s.time >= cycleEnd() && cycleEnd() > a.time)
    {
        const double tb = cycleEnd();
        const double f = (tb - a.time)/(s.time - a.time);
        const auto lerp = [f](double x, double y) { return x + f*(y - x); };
        CycleSample b;
        b.time = tb;
        b.axialStrain = lerp(a.axialStrain, s.axialStrain);
        b.q = lerp(a.q, s.q);
        b.porePressure = lerp(a.porePressure, s.porePressure);
        b.pEff = lerp(a.pEff, s.pEff);
        segment(a, b);
        closeCycle(b);
        a = b;
    }
    segment(a, s);
    include(s);
    last_ = s;
}

namespace
{
// The numbers of a record, in a fixed order (restart)
constexpr const char* recordKeys[] = {"index", "startTime", "endTime", "complete", "qMax", "qMin", "strainMax",
                                      "strainMin", "uMax", "ruMax", "pEffMin", "loopArea"};

void saveRecord(RestartState& s, const std::string& p, const CycleRecord& c)
{
    const double v[] = {double(c.index), c.startTime, c.endTime, c.complete ? 1.0 : 0.0, c.qMax, c.qMin,
                        c.strainMax, c.strainMin, c.uMax, c.ruMax, c.pEffMin, c.loopArea};
    for (std::size_t k = 0; k < std::size(recordKeys); ++k) s[p + recordKeys[k]] = v[k];
}

CycleRecord restoreRecord(const RestartState& s, const std::string& p)
{
    CycleRecord c;
    c.index = restartCount(s, p + "index");
    c.startTime = restartValue(s, p + "startTime");
    c.endTime = restartValue(s, p + "endTime");
    c.complete = restartValue(s, p + "complete") != 0.0;
    c.qMax = restartValue(s, p + "qMax");
    c.qMin = restartValue(s, p + "qMin");
    c.strainMax = restartValue(s, p + "strainMax");
    c.strainMin = restartValue(s, p + "strainMin");
    c.uMax = restartValue(s, p + "uMax");
    c.ruMax = restartValue(s, p + "ruMax");
    c.pEffMin = restartValue(s, p + "pEffMin");
    c.loopArea = restartValue(s, p + "loopArea");
    return c;
}
}

void CycleAnalysis::save(RestartState& s, const std::string& prefix) const
{
    s[prefix + "finished"] = double(done_.size());
    for (std::size_t k = 0; k < done_.size(); ++k) saveRecord(s, prefix + std::to_string(k) + ".", done_[k]);
    saveRecord(s, prefix + "current.", current_);
    s[prefix + "currentEmpty"] = currentEmpty_ ? 1.0 : 0.0;
    s[prefix + "hasLast"] = hasLast_ ? 1.0 : 0.0;
    s[prefix + "last.time"] = last_.time;
    s[prefix + "last.axialStrain"] = last_.axialStrain;
    s[prefix + "last.q"] = last_.q;
    s[prefix + "last.porePressure"] = last_.porePressure;
    s[prefix + "last.pEff"] = last_.pEff;
}

void CycleAnalysis::restore(const RestartState& s, const std::string& prefix)
{
    const std::size_t n = restartCount(s, prefix + "finished");
    if (n > s.size()) dem::fail("restart state: entry '", prefix, "finished' = ", n, " exceeds the state's size");
    done_.clear();
    for (std::size_t k = 0; k < n; ++k) done_.push_back(restoreRecord(s, prefix + std::to_string(k) + "."));
    current_ = restoreRecord(s, prefix + "current.");
    currentEmpty_ = restartValue(s, prefix + "currentEmpty") != 0.0;
    hasLast_ = restartValue(s, prefix + "hasLast") != 0.0;
    last_.time = restartValue(s, prefix + "last.time");
    last_.axialStrain = restartValue(s, prefix + "last.axialStrain");
    last_.q = restartValue(s, prefix + "last.q");
    last_.porePressure = restartValue(s, prefix + "last.porePressure");
    last_.pEff = restartValue(s, prefix + "last.pEff");
}
}
