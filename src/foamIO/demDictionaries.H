/*---------------------------------------------------------------------------*\
Namespace
    Foam::demIO

Description
    Turns constant/demProperties into a dem::World: particles (from a packing
    file or a lattice), the particle contact law (one selectable model per
    axis with <model>Coeffs sub-dictionaries), gravity, neighbour search and
    walls. Missing entries, misspelt entries and unknown model names stop with
    a FatalIOError that names the dictionary and lists the valid choices.

    Example:
    \verbatim
    gravity (0 0 -9.81);
    neighbourSearch { skin 0.0015; sortInterval 20; }
    particles
    {
        type        file;            // file | lattice
        density     2650;
        fileCoeffs  { file "<constant>/packing.xyzr"; }
    }
    contact
    {
        normal      linear;          // none | linear
        linearCoeffs        { kn 5e6; }
        damping     dampingRatio;    // none | dampingRatio | coefficients | massProportional
        dampingRatioCoeffs  { zeta 0.3; }
        tangential  linearCoulomb;   // none | linearCoulomb
        linearCoulombCoeffs { ks 1.25e6; mu 0.6; }
        rolling     none;            // none | linearSpring
    }
    walls
    {
        bottom { type plane; origin (0 0 0); normal (0 0 1); }
        cell   { type cylinder; axisPoint (0 0 0); axis (0 0 1); radius 0.05;
                 side inside; contact { ... } motion { type constantRate; rate 0; } }
    }
    \endverbatim

SourceFiles
    demDictionaries.C

\*---------------------------------------------------------------------------*/

#ifndef demDictionaries_H
#define demDictionaries_H

#include "dictionary.H"
#include "IOdictionary.H"
#include "Time.H"
#include "autoPtr.H"
#include "wordList.H"

#include "dem/World.hpp"
#include "demVectors.H"
#include "laboratory/Specimen.hpp"

#include <memory>

namespace Foam
{
namespace demIO
{

//- What buildWorld made besides the world itself.
struct demScene
{
    //- The triaxial cell, if a wall entry has `type triaxialCell`
    std::unique_ptr<lab::TriaxialCell> cell;
    //- Set if the particles were generated as a specimen
    bool generated = false;
    //- Set if the world was restored exactly from <time>/uniform
    //  (dem/Restart.hpp): particles, walls, contacts, time and step count
    bool restarted = false;
    //- Set if the run continues where an earlier one stopped (restarted
    //  because the start time holds the restart files, not because of
    //  `particles { type state; }`): the loading stages continue too
    bool continued = false;
    //- The DEM time step of the run that wrote the restart files
    scalar restartTimeStep = 0;
    lab::GenerationReport generation;
};

//- Stop with a FatalIOError if dict holds an entry not in `allowed`
//  (catches misspelt optional entries, which would otherwise be ignored).
//  Keywords starting with '_' are left alone: they are variables for $macro
//  expansion.
void checkEntries(const dictionary& dict, const wordList& allowed);

//- A count (number of steps, balls, an interval) read as a signed label
//  and refused below minValue with a FatalIOError naming the entry: a
//  negative count must not wrap into a huge unsigned one.
label readCount(const dictionary& dict, const word& key, label minValue);
label readCountOrDefault(const dictionary& dict, const word& key, label deflt, label minValue);

//- An optional dictionary constant/<name> (couplingProperties,
//  loadingProperties): null only when no such file exists (neither <name>
//  nor <name>.gz). A file that exists is read (MUST_READ) or refused with a
//  FatalIOError naming it and what is wrong: a directory, empty, binary,
//  no FoamFile header, a header class other than dictionary (an unreadable
//  file must never be taken as absent: that would silently run a drained
//  test or no stages).
autoPtr<IOdictionary> optionalDictionary(const Time& runTime, const word& name);

//- Read a selectable name and check it against the valid ones.
word readModelName(const dictionary& dict, const word& key, const wordList& valid);

//- The contact law of one dictionary (particle-particle or one wall's).
dem::ContactModel readContactModel(const dictionary& dict);

//- Add the particles described by dict to world (types file, lattice;
//  specimen is handled by buildWorld).
void readParticles(const dictionary& dict, const Time& runTime, dem::World& world);

//- The uniform/ directory of the time a `type state` restart reads from.
fileName stateDirectory(const dictionary& particles, const Time& runTime);

//- True if the run continues from the start time's uniform/ directory:
//  the start time is not 0 and it holds the three restart files
//  (demParticles.dat, demWalls.dat, demContacts.dat). Then buildWorld reads
//  them whatever `particles { type ...; }` says (no generation).
bool continuesRun(const Time& runTime);

//- Add the walls described by dict (one sub-dictionary per wall; a
//  `type triaxialCell` entry adds the three walls of scene.cell).
void readWalls(const dictionary& dict, const dem::ContactModel& defaultContact,
               dem::World& world, demScene& scene);


//- Everything in demProperties. The time step is set (and checked) from
//  controlDict's deltaT before a specimen is generated and checked again
//  with the final particles.
//  A parallel run passes `generationRanks`: a specimen with
//  `distributed yes` is then generated over the ranks (lab::GenerationRanks).
demScene buildWorld(const dictionary& demProperties, const Time& runTime, dem::World& world,
                    const lab::GenerationRanks& generationRanks = {});

//- Set the DEM time step from controlDict's deltaT, checking the stability
//  limit (demProperties: forceTimeStep yes overrides the check).
//  A restart (scene.restartTimeStep > 0) keeps the time step of the run
//  that wrote it, to the last bit, when deltaT equals it to 1e-9 (deltaT as
//  printed); a deliberately changed deltaT is used as given.
void setTimeStep(const dictionary& demProperties, const Time& runTime, dem::World& world,
                 scalar restartTimeStep = 0);

//- The largest motion of a ball or wall in one DEM step, relative to the
//  smallest ball radius, that start-up accepts (checkMotion, the stages).
constexpr scalar maxStepMotion = 0.05;

//- The smallest ball radius (0 without particles).
scalar minRadius(const dem::World& world);

//- system/controlDict (its path; called before Time reads it):
//  writeInterval must be positive (0 traps in Time, a negative one writes
//  nothing after the start).
void checkControlDict(const fileName& path);

//- After setTimeStep: what moves balls or walls in one DEM step, against
//  maxStepMotion x the smallest radius. Refused (FatalIOError on the entry):
//  a wall's constantRate `rate`. Warned: gravity (the speed after falling
//  the scene's height, sqrt(2 g H)), and forceTimeStep yes with deltaT
//  above World::maxTimeStepFactor x the critical step.
void checkMotion(const dictionary& demProperties, const Time& runTime, const dem::World& world);


} // End namespace demIO
} // End namespace Foam

#endif
