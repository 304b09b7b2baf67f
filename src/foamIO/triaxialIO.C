#include "triaxialIO.H"
#include "demDictionaries.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "IFstream.H"

#include "dem/Error.hpp"
#include "dem/SphereGeometry.hpp"
#include "laboratory/MeasurementSphereCoupling.hpp"
#include "demGuard.H"
#include "waterProperties.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace Foam
{
namespace demIO
{


lab::CellGeometry readCellGeometry(const dictionary& dict)
{
    checkEntries(dict, {"type", "diameter", "height", "contact"});
    lab::CellGeometry g;
    g.diameter = dict.get<scalar>("diameter");
    g.height = dict.get<scalar>("height");
    // (a laboratory cell: from a micrometre to a kilometre; beyond, volumes
    // overflow or underflow)
    for (const scalar x : {g.diameter, g.height})
    {
        if (!(x >= 1e-6 && x <= 1e3))
        {
            FatalIOErrorInFunction(dict)
                << "diameter " << g.diameter << " m and height " << g.height
                << " m must be between 1e-6 and 1e3 m" << exit(FatalIOError);
        }
    }
    return g;
}


lab::SpecimenSpec readSpecimenSpec(const dictionary& particles)
{
    const dictionary& c = particles.subDict("specimenCoeffs");
    checkEntries(c, {"ballDiameter", "packedVoidRatio", "nParticles", "radiusFactor",
        "seed", "growthSteps", "maxRelaxSteps", "relaxTolerance", "velocityResetInterval",
        "generationFriction", "generationRolling", "generationWallRolling", "growth", "generationStress",
        "relaxStagnationWindow", "relaxStagnationFraction", "distributed"});
    // Counts are read signed: a negative one would wrap to a huge size_t
    lab::SpecimenSpec s;
    s.density = particles.get<scalar>("density");
    s.ballDiameter = c.get<scalar>("ballDiameter");
    s.nParticles = readCountOrDefault(c, "nParticles", 0, 0);
    if (s.nParticles == 0) s.packedVoidRatio = c.get<scalar>("packedVoidRatio");
    s.radiusFactor = c.getOrDefault<scalar>("radiusFactor", s.radiusFactor);
    s.seed = readCountOrDefault(c, "seed", 1, 0);
    s.growthSteps = readCountOrDefault(c, "growthSteps", label(s.growthSteps), 0);
    s.maxRelaxSteps = readCountOrDefault(c, "maxRelaxSteps", label(s.maxRelaxSteps), 0);
    s.relaxTolerance = c.getOrDefault<scalar>("relaxTolerance", s.relaxTolerance);
    s.relaxStagnationWindow = readCountOrDefault(c, "relaxStagnationWindow", label(s.relaxStagnationWindow), 0);
    s.relaxStagnationFraction = c.getOrDefault<scalar>("relaxStagnationFraction", s.relaxStagnationFraction);
    s.velocityResetInterval = readCountOrDefault(c, "velocityResetInterval", label(s.velocityResetInterval), 0);
    // Low friction while the balls grow (0.05 unless given) lets them
    // rearrange before they jam, so consolidation starts from a state near
    // the packed void ratio instead of a MPa-stressed frame (Table 2's e0).
    s.generationFriction = c.getOrDefault<scalar>("generationFriction", 0.05);
    // growth: linear (default) or frictionDecrease (YADE's triaxial
    // compaction, Specimen.cpp): it starts from the contact law's friction,
    // so generationFriction must be absent, and needs generationStress
    const word growth = c.getOrDefault<word>("growth", "linear");
    if (growth == "frictionDecrease")
    {
        if (c.found("generationFriction"))
        {
            FatalIOErrorInFunction(c)
                << "growth frictionDecrease starts from the contact law's friction (mu) and lowers it;"
                << " remove generationFriction" << exit(FatalIOError);
        }
        if (!c.found("generationStress"))
        {
            FatalIOErrorInFunction(c)
                << "growth frictionDecrease needs generationStress [Pa] (the mean wall stress the growth"
                << " is servoed to, e.g. the consolidation stress)" << exit(FatalIOError);
        }
        s.growth = lab::GrowthProcedure::frictionDecrease;
        s.generationFriction = -1.0;
        s.generationStress = c.get<scalar>("generationStress");
        if (!(s.generationStress > 0.0 && s.generationStress <= 1e9))
        {
            FatalIOErrorInFunction(c)
                << "generationStress " << s.generationStress << " Pa must be in (0, 1e9]" << exit(FatalIOError);
        }
    }
    else if (growth != "linear")
    {
        FatalIOErrorInFunction(c)
            << "growth " << growth << " is not one of linear, frictionDecrease" << exit(FatalIOError);
    }
    else if (c.found("generationStress"))
    {
        FatalIOErrorInFunction(c)
            << "generationStress is used by growth frictionDecrease only (growth is linear)" << exit(FatalIOError);
    }
    s.distributed = c.getOrDefault<bool>("distributed", s.distributed);
    s.generationRolling = c.getOrDefault<bool>("generationRolling", s.generationRolling);
    s.generationWallRolling = c.getOrDefault<bool>("generationWallRolling", s.generationWallRolling);
    return s;
}



void writeStageProgress(const fileName& uniformDir, const stageProgress& p)
{
    const fileName path = uniformDir/"poroDemStages";
    {
        OFstream os(path + ".tmp");
        os.precision(17);
        os  << "// poroDEM loading stages: where a run is (restart state, written with"
            << " demParticles.dat, demWalls.dat, demContacts.dat)" << nl;
        os.writeEntry("stage", p.stage);
        os.writeEntry("started", p.started);
        if (!p.stageType.empty()) os.writeEntry("stageType", p.stageType);
        os.writeEntry("done", p.done);
        os.writeEntry("nextOutput", p.nextOutput);
        os.writeEntry("tableRows", p.tableRows);
        os.writeEntry("voidRatioPacked", p.voidRatioPacked);
        os.writeEntry("voidRatioInitial", p.voidRatioInitial);
        os.writeEntry("wallClockConsolidation", p.wallClockConsolidation);
        os.writeEntry("wallClockShear", p.wallClockShear);
        os.beginBlock("stageState");
        for (const auto& [key, value] : p.stageState) os.writeEntry(word(key), value);
        os.endBlock();
        if (!os.good())
        {
            FatalErrorInFunction << "Cannot write " << path << exit(FatalError);
        }
    }
    Foam::mv(path + ".tmp", path);
}


bool readStageProgress(const fileName& uniformDir, stageProgress& p)
{
    const fileName path = uniformDir/"poroDemStages";
    if (!isFile(path)) return false;
    IFstream is(path);
    const dictionary d(is);
    p.stage = d.get<label>("stage");
    p.started = d.get<bool>("started");
    p.stageType = d.getOrDefault<word>("stageType", word::null);
    p.done = d.get<bool>("done");
    p.nextOutput = d.get<scalar>("nextOutput");
    p.tableRows = d.get<label>("tableRows");
    p.voidRatioPacked = d.get<scalar>("voidRatioPacked");
    p.voidRatioInitial = d.get<scalar>("voidRatioInitial");
    p.wallClockConsolidation = d.get<scalar>("wallClockConsolidation");
    p.wallClockShear = d.get<scalar>("wallClockShear");
    p.stageState.clear();
    for (const entry& e : d.subDict("stageState")) p.stageState[e.keyword()] = e.get<scalar>();

    // Ranges: a restart file is input like any other (the stage index
    // against loadingProperties is checked by the caller).
    auto bad = [&path](const char* entry, const auto& value, const char* rule)
    {
        FatalErrorInFunction
            << "Restart file " << path << ": entry " << entry << " = " << value << " " << rule
            << exit(FatalError);
    };
    if (p.stage < 0) bad("stage", p.stage, "must be >= 0");
    if (p.tableRows < 0) bad("tableRows", p.tableRows, "must be >= 0");
    if (!std::isfinite(p.nextOutput)) bad("nextOutput", p.nextOutput, "must be finite");
    for (const auto& [name, v] : {std::pair<const char*, scalar>{"voidRatioPacked", p.voidRatioPacked},
                                  {"voidRatioInitial", p.voidRatioInitial}})
    {
        // -1: not known yet (a specimen read from a file, consolidation not done)
        if (!std::isfinite(v) || (v < 0 && v != -1)) bad(name, v, "must be finite and >= 0 (or -1: not known)");
    }
    for (const auto& [name, v] : {std::pair<const char*, scalar>{"wallClockConsolidation", p.wallClockConsolidation},
                                  {"wallClockShear", p.wallClockShear}})
    {
        if (!std::isfinite(v) || v < 0) bad(name, v, "must be finite and >= 0");
    }
    for (const auto& [key, v] : p.stageState)
    {
        if (!std::isfinite(v)) bad(("stageState/" + key).c_str(), v, "must be finite");
    }
    return true;
}


triaxialOutput::triaxialOutput(const Time& runTime, label keepRows)
:
    runTime_(runTime),
    dir_(runTime.globalPath()/"postProcessing"/"triaxial"),
    writes_(Pstream::master())
{
    if (writes_) mkDir(dir_/"0");
    const fileName path = dir_/"0"/"triaxial.dat";

    // A continued run: the rows written before the restart time (those
    // after it, from a run that went further, are dropped as OpenFOAM
    // truncates a time series).
    std::vector<std::string> kept;
    if (keepRows > 0)
    {
        if (!isFile(path))
        {
            FatalErrorInFunction << "The run continues after " << keepRows << " rows of " << path
                << ", which does not exist" << exit(FatalError);
        }
        std::ifstream in(path);
        std::string line;
        while (std::getline(in, line))
        {
            if (line.empty() || line[0] == '#') continue;
            std::istringstream row(line);
            lab::TriaxialState s;
            if (!(row >> s.time >> s.axialStrain >> s.volumetricStrain >> s.voidRatio >> s.sigma1
                      >> s.sigma3 >> s.sigma1Eff >> s.sigma3Eff >> s.porePressure >> s.sEff >> s.t
                      >> s.pEff >> s.q >> s.coordination))
            {
                FatalErrorInFunction << "Cannot read row '" << line.c_str() << "' of " << path
                    << exit(FatalError);
            }
            kept.push_back(line);
            history_.push_back(s);
            if (label(kept.size()) == keepRows) break;
        }
        if (label(kept.size()) < keepRows)
        {
            FatalErrorInFunction << path << " has " << label(kept.size()) << " rows, the run continues"
                << " after " << keepRows << exit(FatalError);
        }
        Info<< "Continuing " << path << " after its first " << keepRows << " rows" << nl;
    }

    kept_.swap(kept);
    // A new run starts its table now; a continued one rewrites it (the kept
    // rows) when it has something to add, so that a run that stops during
    // start-up leaves the table as it found it.
    if (keepRows < 0) openTable();
}


triaxialOutput::~triaxialOutput()
{
    openTable();
}


void triaxialOutput::openTable() const
{
    if (table_ || !writes_) return;
    table_.reset(new OFstream(dir_/"0"/"triaxial.dat"));
    *table_
        << "# time axialStrain volumetricStrain voidRatio sigma1 sigma3 sigma1Eff"
        << " sigma3Eff porePressure sEff t pEff q coordination" << nl
        << "# stresses [Pa] compression positive; strains from the start of shearing,"
        << " compression positive; MIT s'=(s1'+s3')/2, t=(s1'-s3')/2;"
        << " Cambridge p'=(s1'+2s3')/3, q=s1'-s3'" << nl
        << "# sigma1, sigma3: TOTAL stresses on the plates and the cylinder (contacts + the pore"
        << " water's load on the wall); porePressure u: the coupling's mean pore pressure (meshDarcy:"
        << " volume mean over the mesh; postProcessing/meshDarcy has the water's load on each wall);"
        << " sigma1Eff = sigma1 - u, sigma3Eff = sigma3 - u" << nl;
    for (const std::string& line : kept_) *table_ << line.c_str() << nl;
    table_->flush();
    kept_.clear();
}


void triaxialOutput::writeConsolidation
(
    label stage,
    const lab::ConsolidationStage& c,
    const lab::TriaxialCell& cell
)
{
    openTable();
    if (!consolidation_ && writes_)
    {
        consolidation_.reset(new OFstream(dir_/"0"/"consolidation.dat"));
        *consolidation_
            << "# stage time volume solidVolume voidRatio porosity sigmaBottom sigmaTop"
            << " sigmaRadial porePressure drained" << nl
            << "# the state at the end of each isotropicConsolidation stage; stresses [Pa]"
            << " compression positive, TOTAL when the coupling loads the walls;"
            << " porePressure the coupling's mean excess pressure (0 when drained)" << endl;
    }
    const scalar V = cell.volume(), Vs = lab::solidVolume(cell.world());  // (collective)
    if (!writes_) return;
    OFstream& os = *consolidation_;
    os.precision(12);
    os  << stage << ' ' << cell.world().time() << ' ' << V << ' ' << Vs << ' '
        << V/Vs - 1 << ' ' << 1 - Vs/V << ' ' << c.bottomStress() << ' '
        << c.topStress() << ' ' << cell.radialStress() << ' ' << c.porePressure()
        << ' ' << label(c.drained()) << endl;
}


void triaxialOutput::write(const lab::TriaxialState& s)
{
    openTable();
    history_.push_back(s);
    if (!writes_) return;
    OFstream& os = *table_;
    os  << s.time << ' ' << s.axialStrain << ' ' << s.volumetricStrain << ' '
        << s.voidRatio << ' ' << s.sigma1 << ' ' << s.sigma3 << ' '
        << s.sigma1Eff << ' ' << s.sigma3Eff << ' ' << s.porePressure << ' '
        << s.sEff << ' ' << s.t << ' ' << s.pEff << ' ' << s.q << ' '
        << s.coordination << endl;  // flushed: readable while running
}


void triaxialOutput::writeCycles(const lab::CyclicTriaxialStage& stage, const bool final)
{
    cyclic_ = &stage;
    const std::size_t n = stage.cycles().cycles().size();
    if (!final && n == cyclesWritten_) return;
    cyclesWritten_ = n;
    if (!writes_) return;
    const std::vector<lab::CycleRecord> rows = final ? stage.allCycles() : stage.cycles().cycles();
    OFstream os(dir_/"0"/"cycles.dat");
    os  << "# cycle complete startTime endTime qMax qMin strainMax strainMin doubleAmplitudeStrain"
        << " uMax ruMax pEffMin shearModulus dampingRatio loopArea" << nl
        << "# one row per cycle of the cyclicTriaxial stage (a cycle = one loading period T = "
        << stage.spec().period << " s from t0 = " << stage.cycles().startTime() << " s; complete 0: the cycle"
        << " the stage stopped in, not a full period); times [s]; stresses [Pa] compression positive;"
        << " strains axial from the start of the stage" << nl
        << "# doubleAmplitudeStrain = strainMax - strainMin; ruMax = uMax/sigma'3,0 (sigma'3,0 = "
        << stage.sigma3Eff0() << " Pa); shearModulus G = (qMax - qMin)/(3 (strainMax - strainMin)) [Pa];"
        << " loopArea W_D = closed integral of q d(eps_a) [J/m3]; dampingRatio D = W_D/(4 pi W_S),"
        << " W_S = (qMax - qMin)(strainMax - strainMin)/8" << nl;
    os.precision(10);
    for (const lab::CycleRecord& c : rows)
    {
        os  << label(c.index) << ' ' << label(c.complete) << ' ' << c.startTime << ' ' << c.endTime << ' '
            << c.qMax << ' ' << c.qMin << ' ' << c.strainMax << ' ' << c.strainMin << ' '
            << c.doubleAmplitudeStrain() << ' ' << c.uMax << ' ' << c.ruMax << ' ' << c.pEffMin << ' '
            << c.shearModulus() << ' ' << c.dampingRatio() << ' ' << c.loopArea << nl;
    }
}


void triaxialOutput::writeCyclicSummary(Ostream& os) const
{
    const lab::CyclicTriaxialStage& c = *cyclic_;
    const lab::CyclicSpec& spec = c.spec();
    const bool stress = spec.control == lab::CyclicSpec::Control::stress;
    os.writeEntry("cyclicControl", word(stress ? "stress" : "strain"));
    os.writeEntry("cyclicPeriod", spec.period);
    os.writeEntry("sigma3Eff0", c.sigma3Eff0());
    os.writeEntry("deviator0", c.deviator0());
    if (stress)
    {
        os.writeEntry("deviatorAmplitude", c.deviatorAmplitude());
        os.writeEntry("csr", c.deviatorAmplitude()/(2*c.sigma3Eff0()));
    }
    else
    {
        os.writeEntry("strainAmplitude", spec.strainAmplitude);
    }
    os.writeEntry("cyclesFinished", label(c.cycles().cycles().size()));
    os.writeEntry("stopCriterion", word(lab::nameOf(c.stopReason())));
    os.writeEntry("stopCycle", label(c.stopCycle()));
    os.writeEntry("stopCycles", c.stopCycles());
    // The cycles elapsed when each criterion was first met (-1: not met or not used)
    os.writeEntry("cyclesToPorePressureRatio", c.cyclesToPorePressureRatio());
    os.writeEntry("cyclesToDoubleAmplitudeStrain", c.cyclesToDoubleAmplitude());
    scalar ruMax = 0, daMax = 0;
    const std::vector<lab::CycleRecord> all = c.allCycles();
    for (const lab::CycleRecord& r : all)
    {
        ruMax = max(ruMax, r.ruMax);
        daMax = max(daMax, r.doubleAmplitudeStrain());
    }
    os.writeEntry("porePressureRatioMax", ruMax);
    os.writeEntry("doubleAmplitudeStrainMax", daMax);
    if (stress && c.deviatorAmplitude() > 0)
    {
        // The plate servo: each full cycle's peaks |q - q0| over the target
        // amplitude, their mean and the worst
        scalar sum = 0, worst = 0;
        label n = 0;
        for (const lab::CycleRecord& r : c.cycles().cycles())
        {
            for (const scalar peak : {r.qMax - c.deviator0(), c.deviator0() - r.qMin})
            {
                const scalar e = peak/c.deviatorAmplitude() - 1;
                sum += e;
                worst = mag(e) > mag(worst) ? e : worst;
                ++n;
            }
        }
        os.writeEntry("peakDeviatorErrorMean", n ? sum/n : 0);
        os.writeEntry("peakDeviatorErrorWorst", worst);
        // (q - q0)/(q* - q0) at its smallest in the first cycle where |q* - q0| >= q_cyc/2
        os.writeEntry("firstCycleTracking", c.firstCycleTracking());
    }
    os  << "// cyclicBehaviour rule: " << lab::cyclicBehaviourRule() << nl;
    os.writeEntry("cyclicBehaviour", word(lab::nameOf(c.behaviour())));
}


void triaxialOutput::writeSummary
(
    label nParticles,
    scalar voidRatioPacked,
    scalar voidRatioInitial,
    const word& couplingModel,
    scalar wallClockConsolidation,
    scalar wallClockShear
) const
{
    if (!writes_) return;
    openTable();
    OFstream os(dir_/"summary");
    os  << "// poroDEM triaxial test summary (stresses in Pa, angles in degrees;"
        << " MIT measures s' and t)" << nl;
    os.writeEntry("couplingModel", couplingModel);
    os.writeEntry("nParticles", nParticles);
    os.writeEntry("voidRatioPacked", voidRatioPacked);
    os.writeEntry("voidRatioInitial", voidRatioInitial);

    if (!history_.empty())
    {
        // sin(phi') = t/s' is meaningless where s' has (almost) vanished, as
        // in a liquefied specimen: the peak is taken over s' >= 5 % of s'0.
        const lab::TriaxialState& first = history_.front();
        scalar peakSin = 0, uPeak = -GREAT;
        for (const auto& s : history_)
        {
            if (s.sEff >= 0.05*first.sEff && s.sEff > SMALL) peakSin = max(peakSin, s.t/s.sEff);
            uPeak = max(uPeak, s.porePressure);
        }
        const lab::TriaxialState& last = history_.back();
        os.writeEntry("peakFrictionAngle", asin(min(peakSin, scalar(1)))*180/dem::pi);
        // Steady state: the mean over the last 10 % of the strain range
        // (lab::finalMean, what the behaviour class uses); the last state's
        // values beside it.
        scalar tFinal = last.t, pFinal = last.pEff;
        try
        {
            if (history_.size() >= 3)
            {
                tFinal = lab::finalMean(history_, &lab::TriaxialState::t);
                pFinal = lab::finalMean(history_, &lab::TriaxialState::pEff);
            }
        }
        catch (const dem::Error&) {}   // too short a history: the last state (warned below)
        os.writeEntry("steadyStateDeviator", tFinal);
        os.writeEntry("pEffFinalOverInitial", first.pEff > SMALL ? pFinal/first.pEff : 0);
        os.writeEntry("deviatorLast", last.t);
        os.writeEntry("pEffLastOverInitial", first.pEff > SMALL ? last.pEff/first.pEff : 0);
        os.writeEntry("porePressurePeak", uPeak);
        os.writeEntry("porePressureFinal", last.porePressure);
        os.writeEntry("volumetricStrainFinal", last.volumetricStrain);
        os.writeEntry("axialStrainFinal", last.axialStrain);
        // Too short a history (or one with p'0 <= 0) cannot be classified;
        // a cyclic test is classified by its cycles (below).
        word behaviour(cyclic_ ? lab::nameOf(cyclic_->behaviour()) : "undetermined");
        try
        {
            if (history_.size() >= 3 && !cyclic_)
            {
                behaviour = lab::nameOf(lab::classify(history_));
                // What the class was decided on (TriaxialTest.hpp).
                const bool undrained = std::any_of(history_.begin(), history_.end(),
                    [](const lab::TriaxialState& st) { return st.porePressure != 0; });
                if (undrained)   // as classify() decides it
                {
                    const lab::UndrainedFeatures f = lab::undrainedFeatures(history_);
                    os.writeEntry("porePressurePositiveUntil", f.positiveUntil);
                    os.writeEntry("deviatorSoftening", f.softening);
                }
            }
        }
        catch (const dem::Error& e)
        {
            WarningInFunction << "behaviour not classified: " << e.what() << endl;
        }
        os.writeEntry("behaviour", behaviour);
    }
    if (cyclic_) writeCyclicSummary(os);
    os.writeEntry("wallClockConsolidation", wallClockConsolidation);
    os.writeEntry("wallClockShear", wallClockShear);
    os.writeEntry("wallClockTotal", runTime_.elapsedClockTime());
}

} // End namespace demIO
} // End namespace Foam
