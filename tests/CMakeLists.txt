# Unit tests of the DEM core: one GoogleTest executable per tests/dem/*.cpp,
# linked against the wmake-built libdemCore.so (laboratory tests below).  Driven by ../Alltest:
#   cmake -S tests -B build/tests && cmake --build build/tests
#   ctest --test-dir build/tests
cmake_minimum_required(VERSION 3.16)
project(poroDEMTests LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/demCore.cmake)

find_package(GTest REQUIRED)
include(GoogleTest)
enable_testing()

# One GoogleTest executable per <dir>/*.cpp, linked against the given
# wmake-built libraries.
function(addUnitTests dir)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    foreach(src IN LISTS sources)
        get_filename_component(name ${src} NAME_WE)
        add_executable(${name} ${src})
        target_compile_options(${name} PRIVATE -Wall -Wextra -O2)
        target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
        gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
    endforeach()
endfunction()

addUnitTests(dem demCore)                                   # DEM core
addUnitTests(laboratory triaxialLab demCore)                # triaxial laboratory
addUnitTests(porePressure porePressure demCore)             # measurement spheres

# The parts of meshDarcy without an OpenFOAM type (src/coupling): their
# sources compiled into each test (libporoDemCoupling links OpenFOAM).
set(couplingSources heldParticleForces.C fluidStiffness.C waterStiffenedServo.C)
list(TRANSFORM couplingSources PREPEND "$ENV{PORODEM_DIR}/src/coupling/")
set_source_files_properties(${couplingSources} PROPERTIES LANGUAGE CXX)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/coupling/*.cpp)
foreach(src IN LISTS sources)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} ${couplingSources})
    target_include_directories(${name} PRIVATE "$ENV{PORODEM_DIR}/src/coupling")
    target_compile_options(${name} PRIVATE -Wall -Wextra -O2)
    target_link_libraries(${name} PRIVATE triaxialLab demCore GTest::gtest GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX coupling.)
endforeach()

# OpenFOAM applications: does the solver start with the runtime environment
# (WM_PROJECT_DIR for etc/controlDict, LD_LIBRARY_PATH for libdemCore)?
set(poroDemFoam "$ENV{PORODEM_APPBIN}/poroDemFoam")
if(EXISTS "${poroDemFoam}")
    add_test(NAME app.poroDemFoam.help COMMAND "${poroDemFoam}" -help)
    set_tests_properties(app.poroDemFoam.help PROPERTIES
        PASS_REGULAR_EXPRESSION "Usage: poroDemFoam")
endif()

# Tutorials with their regression checks, run in scratch copies.
set(tutorials "$ENV{PORODEM_DIR}/tutorials")
set(scratch "${CMAKE_CURRENT_BINARY_DIR}/scratch")
foreach(tutorial dem/settlingBox triaxialDrained triaxialConstantVolume triaxialMeasurementSphere
        undrainedTriaxial)
    string(REPLACE "/" "." testName "tutorial.${tutorial}")
    add_test(NAME ${testName}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/${tutorial}" "${scratch}/${tutorial}")
    set_tests_properties(${testName} PROPERTIES TIMEOUT 600)
endforeach()

# cases/okada2007 with its shared settings: test 8 (dense) to 3 % axial
# strain, its class and figures against the paper's (README there).
add_test(NAME cases.okada2007.test08short
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/okadaShortTest "$ENV{PORODEM_DIR}/cases/okada2007"
            "${scratch}/okada2007")
set_tests_properties(cases.okada2007.test08short PROPERTIES TIMEOUT 600)
# cases/okada2007/makeTable3 (issue 22) on synthetic summaries made from
# Tables 2-3: the paper's own numbers give 14 of 14 classes, every target
# ok and steady-state lines equal to the paper's (delta e 0); every e0
# shifted by 0.03 shifts both lines by 0.03 and fails the e0 and line
# targets; a partial set leaves README.md alone (tests/foam/okadaTable3)
add_test(NAME cases.okada2007.makeTable3
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/okadaTable3 "$ENV{PORODEM_DIR}/cases/okada2007"
            "${scratch}/okadaTable3")
set_tests_properties(cases.okada2007.makeTable3 PROPERTIES TIMEOUT 120)

# Bad input stops poroDemFoam with a message naming the problem.
add_test(NAME app.poroDemFoam.badInput
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/badInput "${tutorials}/dem/settlingBox" "${tutorials}/triaxialDrained" "${scratch}/badInput")

# Inputs that used to trap, abort or wrap a negative count: a FatalError
# naming the entry, earlier results untouched; a killed run keeps its log.
add_test(NAME app.poroDemFoam.badInputTraps
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/badInputTraps "${tutorials}" "${scratch}/badInputTraps")
set_tests_properties(app.poroDemFoam.badInputTraps PROPERTIES TIMEOUT 300)

# Issue 15, silent wrong physics: inputs that ran to the end with wrong
# physics are refused at start-up (or warned about) with the entry named,
# earlier results untouched (tests/foam/badInputLib.sh); one test per class.
foreach(class unreadable waterSpring motion ranges)
    add_test(NAME app.poroDemFoam.badInputPhysics.${class}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/badInputPhysics ${class} "${tutorials}" "${scratch}/badInputPhysics")
    set_tests_properties(app.poroDemFoam.badInputPhysics.${class} PROPERTIES TIMEOUT 120)
endforeach()

# The coupled-step benchmark runs and prints its figures (a very short shear;
# the figures themselves are for benchmarks/coupledStep/Allrun, not asserted)
add_test(NAME benchmarks.coupledStep.short COMMAND "$ENV{PORODEM_DIR}/benchmarks/coupledStep/Allrun" 0.0005)
set_tests_properties(benchmarks.coupledStep.short PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "fluidUpdate.solve.perCall: [0-9].*updateInDemSteps: [0-9].*fasterThanYade: [0-9]")

# doc/input.md lists every dictionary entry the code reads
add_test(NAME doc.inputReference COMMAND /usr/bin/python3 "$ENV{PORODEM_DIR}/bin/tools/inputEntries.py" "$ENV{PORODEM_DIR}")

# The triaxial plotting utility (synthetic data, PNGs checked).
add_test(NAME tools.plotTriaxial COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/testPlotTriaxial)

# Shearing restarts from the consolidated state of the constant-volume tutorial.
set_tests_properties(tutorial.triaxialConstantVolume PROPERTIES FIXTURES_SETUP consolidatedCase)
add_test(NAME app.poroDemFoam.restartShear
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/restartShear "${scratch}/triaxialConstantVolume" "${scratch}/restartShear")
set_tests_properties(app.poroDemFoam.restartShear PROPERTIES FIXTURES_REQUIRED consolidatedCase TIMEOUT 600)
# startFrom latestTime: the tutorial stopped in consolidation and in shearing
# and continued twice ends bit-identical to the uninterrupted run (restart files).
add_test(NAME app.poroDemFoam.restartExact
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/restartExact "${scratch}/triaxialConstantVolume" "${scratch}/restartExact")
set_tests_properties(app.poroDemFoam.restartExact PROPERTIES FIXTURES_REQUIRED consolidatedCase TIMEOUT 600)
# The same for a free run (settlingBox, no stages): stopped at 0.5 s, continued
# to 1 s (fixture settledBox: set up below for tools.paraviewCloud).
add_test(NAME app.poroDemFoam.restartFreeRun
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/restartFreeRun "${scratch}/dem/settlingBox" "${scratch}/restartFreeRun")
set_tests_properties(app.poroDemFoam.restartFreeRun PROPERTIES FIXTURES_REQUIRED settledBox TIMEOUT 600)

# ParaView's OpenFOAM reader (paraFoam) and foamToVTK on the settled box:
# particle count, cloud and cell fields, a rendered PNG (bin/paraviewCheck).
set_property(TEST tutorial.dem.settlingBox APPEND PROPERTY FIXTURES_SETUP settledBox)
add_test(NAME tools.paraviewCloud
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/paraviewCloud "${scratch}/dem/settlingBox" "${scratch}/paraviewCloud")
set_tests_properties(tools.paraviewCloud PROPERTIES FIXTURES_REQUIRED settledBox TIMEOUT 300)

# Fluid-only Darcy solver (meshDarcy, issue 5): Terzaghi consolidation against
# the analytic series with a refinement study, bad input to darcyFoam, and the
# strain-rate source (undrained rise, drained steady state).
add_test(NAME tutorial.terzaghi.fluidOnly
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/terzaghi/fluidOnly" "${scratch}/terzaghi/fluidOnly")
set_tests_properties(tutorial.terzaghi.fluidOnly PROPERTIES TIMEOUT 300)
add_test(NAME app.darcyFoam.badInput
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/badInputDarcy "${tutorials}/terzaghi/fluidOnly" "${scratch}/badInputDarcy")
set_tests_properties(app.darcyFoam.badInput PROPERTIES TIMEOUT 300)
add_test(NAME app.darcyFoam.strainRateSource
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/darcySource "${tutorials}/terzaghi/fluidOnly" "${scratch}/darcySource")
set_tests_properties(app.darcyFoam.strainRateSource PROPERTIES TIMEOUT 300)

# Particle <-> mesh coupling layer (src/coupling/particleMeshMap, issue 5):
# conservation, smoothness across faces, void volume under compression,
# forces and patchForce, on three blockMesh boxes (Test-particleMeshMap).
add_test(NAME coupling.particleMeshMap
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/particleMeshMap "${scratch}/particleMeshMap")
set_tests_properties(coupling.particleMeshMap PROPERTIES TIMEOUT 300)

# couplingModel meshDarcy in the triaxial solver (issue 5): bad input to the
# coupling stops poroDemFoam with a message naming the problem.
add_test(NAME app.poroDemFoam.meshDarcyBadInput
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/meshDarcyBadInput "${tutorials}/undrainedTriaxial" "${scratch}/meshDarcyBadInput")
set_tests_properties(app.poroDemFoam.meshDarcyBadInput PROPERTIES TIMEOUT 300)

# The undrained meshDarcy tutorial as paraFoam sees it: mesh fields p,
# porosity, epsilonDot, Us and the cloud's pore pressure p at the latest time.
set_property(TEST tutorial.undrainedTriaxial APPEND PROPERTY FIXTURES_SETUP undrainedTriaxialCase)
add_test(NAME tools.paraviewMeshDarcy
    COMMAND $ENV{PORODEM_DIR}/bin/paraviewCheck "${scratch}/undrainedTriaxial" --particles 475
        --cell-field p --cell-field porosity --cell-field epsilonDot --cell-field Us
        --cloud-field p --color-by p --png "${scratch}/undrainedTriaxial/p.png")
set_tests_properties(tools.paraviewMeshDarcy PROPERTIES FIXTURES_REQUIRED undrainedTriaxialCase TIMEOUT 300)
# startFrom latestTime in the middle of meshDarcy shearing (issue 5, Restart):
# the tutorial shortened to 1 % strain, stopped at 0.1 s and continued, ends
# bit-identical to the uninterrupted run (fluid state in uniform/meshDarcyState);
# the same for skemptonB's undrained isotropic loading and a static scene.
add_test(NAME app.poroDemFoam.restartMeshDarcy
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/restartMeshDarcy "${tutorials}/undrainedTriaxial" "${tutorials}/skemptonB"
        "${CMAKE_CURRENT_SOURCE_DIR}/foam/meshDarcySceneCase" "${scratch}/restartMeshDarcy")
set_tests_properties(app.poroDemFoam.restartMeshDarcy PROPERTIES TIMEOUT 300)

# Skempton's B with meshDarcy (issue 5): drained K_skel and undrained
# isotropic loading of the 493-ball specimen for Kf = 2.1e6, 2.1e7, 2.1e8 Pa.
add_test(NAME tutorial.skemptonB
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/skemptonB" "${scratch}/skemptonB")
set_tests_properties(tutorial.skemptonB PROPERTIES TIMEOUT 300)

# Real water, Kf = 2.1e9 Pa (issue 18; doc/meshDarcy.md, "Real water"):
# Skempton's B for load steps 20 -> 22 and 20 -> 40 kPa within 1 % of
# 1/(1 + n K_skel/Kf); the undrained triaxial test with the total sigma3 held
# at 20 kPa (mean |error| < 2 %, 99th percentile < 5 %) to REAL_WATER_STRAIN
# (the strain that fits in about 2 minutes on one core).
add_test(NAME tutorial.skemptonB.realWater
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/skemptonB" "${scratch}/skemptonB.realWater"
        -realWater)
set_tests_properties(tutorial.skemptonB.realWater PROPERTIES TIMEOUT 300)
# ... and on a loose specimen (packed e 0.90, seed 7): B at 2.1e9 within 1 %
add_test(NAME tutorial.skemptonB.realWaterLoose
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/skemptonB" "${scratch}/skemptonB.realWaterLoose"
        -realWaterLoose)
set_tests_properties(tutorial.skemptonB.realWaterLoose PROPERTIES TIMEOUT 300)
set(REAL_WATER_STRAIN 0.02)  # axial strain of tutorial.undrainedTriaxial.realWater
add_test(NAME tutorial.undrainedTriaxial.realWater
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/undrainedTriaxial"
        "${scratch}/undrainedTriaxial.realWater" -realWater ${REAL_WATER_STRAIN})
set_tests_properties(tutorial.undrainedTriaxial.realWater PROPERTIES TIMEOUT 600)

# Terzaghi with particles (issue 5): drained oedometric step (m_v), then the
# same step with a drained top (sourceParticles skeleton, skeletonMinContacts
# 4); c_v fitted to the whole history and of the late decay within 10 % of
# the prediction, the amplitude within 5 % of B (doc/meshDarcy.md).
add_test(NAME tutorial.terzaghi.particles
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/terzaghi/particles" "${scratch}/terzaghi/particles")
set_tests_properties(tutorial.terzaghi.particles PROPERTIES TIMEOUT 1200 COST 1000)

# meshDarcy in a static scene (a box of plane walls named like the patches):
# uniform gradient -> forces on the balls and walls; closed box compressed by
# its plate -> the water's mass balance (tests/foam/meshDarcySceneCase).
add_test(NAME coupling.meshDarcyScene
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/meshDarcyScene "${CMAKE_CURRENT_SOURCE_DIR}/foam/meshDarcySceneCase" "${scratch}/meshDarcyScene")
set_tests_properties(coupling.meshDarcyScene PROPERTIES TIMEOUT 300)

# Lost or overwritten results on restart (issue 15): a continued run whose
# state is missing, incomplete, locked by another run or damaged (nan/inf,
# negative or absurd counts, coincident particles, meshDarcyState out of
# range) stops before it writes anything, naming the file or entry; an
# incomplete latest time or a stale lock is passed over with a warning.
add_test(NAME app.poroDemFoam.badInputRestart
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/badInputRestart "${tutorials}/triaxialConstantVolume"
            "${tutorials}/undrainedTriaxial" "${scratch}/badInputRestart")
set_tests_properties(app.poroDemFoam.badInputRestart PROPERTIES TIMEOUT 300)
# Killed ten times with SIGKILL at seeded random moments (and once with
# SIGTERM), continued each time with startFrom latestTime: the table and the
# final state equal the uninterrupted run's, bit for bit.
add_test(NAME app.poroDemFoam.restartFault
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/restartFault "${tutorials}/triaxialConstantVolume"
            "${scratch}/restartFault")
set_tests_properties(app.poroDemFoam.restartFault PROPERTIES TIMEOUT 300)

# Issue 19, the studies (cases/studies): the scripts run on a tiny set (two
# specimens, 0.05 % strain, a few runs per study) and write every table and
# figure of the report into the scratch directory (doc/studies/ is not
# touched; the quick and full sets are not run by CTest).
add_test(NAME studies.tiny
    COMMAND "$ENV{PORODEM_DIR}/cases/studies/Allrun" -tiny -clean -work "${scratch}/studies" -out "${scratch}/studies/report")
set_tests_properties(studies.tiny PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "studies: wrote .*studies: tiny set, [0-9]+ runs"
    FAIL_REGULAR_EXPRESSION "FAILED|Traceback|missing")

# Issue 21, cyclic triaxial loading: the tutorial (a loose specimen at
# constant volume liquefies, the plate servo's peaks within 5 %); a restart
# in the middle of the cyclic stage continues bit-identically; the stage
# with the drained and meshDarcy couplings and strain control (two cycles
# each, meshDarcy restarted mid-stage); its bad input.
add_test(NAME tutorial.cyclicTriaxial
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/cyclicTriaxial" "${scratch}/cyclicTriaxial")
set_tests_properties(tutorial.cyclicTriaxial PROPERTIES TIMEOUT 300 FIXTURES_SETUP cyclicCase)
add_test(NAME app.poroDemFoam.cyclicRestart
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/cyclicRestart "${scratch}/cyclicTriaxial" "${scratch}/cyclicRestart")
set_tests_properties(app.poroDemFoam.cyclicRestart PROPERTIES FIXTURES_REQUIRED cyclicCase TIMEOUT 300)
add_test(NAME app.poroDemFoam.cyclicCouplings
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/cyclicCouplings "${tutorials}" "${scratch}/cyclicCouplings")
set_tests_properties(app.poroDemFoam.cyclicCouplings PROPERTIES TIMEOUT 300)
add_test(NAME app.poroDemFoam.cyclicBadInput
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/cyclicBadInput "${tutorials}/cyclicTriaxial" "${scratch}/cyclicBadInput")
set_tests_properties(app.poroDemFoam.cyclicBadInput PROPERTIES TIMEOUT 300)
# The case series cases/cyclicLiquefaction on its tiny set (two CSR values of
# the loose specimen: both liquefy, the fit CSR = a N_L^-b and CRR15 written)
add_test(NAME cases.cyclicLiquefaction.tiny
    COMMAND "$ENV{PORODEM_DIR}/cases/cyclicLiquefaction/Allrun" -tiny -clean -work "${scratch}/cyclicLiquefaction")
set_tests_properties(cases.cyclicLiquefaction.tiny PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "loose constantVolume [0-9.e+-]+ [0-9.e+-]+ [0-9.e+-]+ 2"
    FAIL_REGULAR_EXPRESSION "FAILED|Traceback")
# Issue 20, parallel runs (doc/parallel.md): the DEM distributed by space
# against the serial run. The unit tests (tests/dem/testParallelGhosts.cpp,
# threads as ranks) are found by addUnitTests above; this one runs the
# settling box with mpirun -np 2 poroDemFoam -parallel and reconstructPar
# and compares it with the serial run at every write time (tolerances in the
# script); a case decomposed for 2 ranks run on 3 must stop with an error.
add_test(NAME app.poroDemFoam.parallelSettling
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/parallelSettling "${tutorials}/dem/settlingBox" "${scratch}/parallelSettling")
set_tests_properties(app.poroDemFoam.parallelSettling PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "parallelSettling: all checks passed")
# The laboratory in parallel: the constant-volume triaxial tutorial to 0.5 %
# serial and with mpirun -np 2 (measurements summed over the ranks, the
# master's postProcessing/triaxial), a parallel restart from the end of
# consolidation (tolerances in the script).
add_test(NAME app.poroDemFoam.parallelTriaxial
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/parallelTriaxial "${tutorials}/triaxialConstantVolume" "${scratch}/parallelTriaxial")
set_tests_properties(app.poroDemFoam.parallelTriaxial PROPERTIES TIMEOUT 240
    PASS_REGULAR_EXPRESSION "parallelTriaxial: all checks passed")
# meshDarcy in parallel: the undrainedTriaxial tutorial to 0.2 % serial,
# reordered and with mpirun -np 2; both continued from the serial
# consolidated state, serial and parallel: the deposited porosity, p, Us,
# the balls' p, the tables compared write by write; reconstructPar's case
# in ParaView's reader; the serial-only options refused; the parallel run
# stopped in the middle of the shear and continued on 2 ranks from
# processor*/<t>: rows and final state identical (tolerances in the script).
add_test(NAME app.poroDemFoam.parallelMeshDarcy
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/parallelMeshDarcy "${tutorials}/undrainedTriaxial" "${scratch}/parallelMeshDarcy")
set_tests_properties(app.poroDemFoam.parallelMeshDarcy PROPERTIES TIMEOUT 400
    PASS_REGULAR_EXPRESSION "parallelMeshDarcy: all checks passed")
# The per-processor parts of a parallel run's restart state that do not make
# a whole (a part missing, of another write, of another processor, counts
# that do not add up; a serial run from reconstructPar's copy of processor0's
# part; poroDemReconstructState on an interrupted part): a FatalError naming
# the file, nothing written (tests/foam/badInputLib.sh).
add_test(NAME app.poroDemFoam.badInputParallelRestart
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/badInputParallelRestart "${tutorials}/dem/settlingBox"
        "${scratch}/badInputParallelRestart")
set_tests_properties(app.poroDemFoam.badInputParallelRestart PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "badInputParallelRestart: 0 failure")
# Specimen generation over the ranks (specimenCoeffs distributed yes): the
# undrainedTriaxial specimen serial and on 2 ranks, twice; the same balls and
# radii, identical 2-rank runs, a packing like the serial one (tolerances in
# the script); distributed no on 2 ranks gives the serial specimen exactly.
add_test(NAME app.poroDemFoam.parallelGeneration
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/parallelGeneration "${tutorials}/undrainedTriaxial" "${scratch}/parallelGeneration")
set_tests_properties(app.poroDemFoam.parallelGeneration PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "parallelGeneration: all checks passed")

# cyclic2
# Issue 21, the plate servo with stiff water (tests/foam/cyclicStiffWater):
# meshDarcy, closed, k = 1e-7 m/s, pressureInterpolation kernel: every peak
# of two cycles within 5 % (cellPoint's figures printed for comparison).
add_test(NAME app.poroDemFoam.cyclicStiffWater
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/cyclicStiffWater "${tutorials}" "${scratch}/cyclicStiffWater")
set_tests_properties(app.poroDemFoam.cyclicStiffWater PROPERTIES TIMEOUT 300)

# water3: real water (issue 18) on a loose specimen that liquefies
# (undrainedTriaxial ./Allrun -realWaterLoose, packed e 0.90): to
# REAL_WATER_STRAIN, the total sigma3 of the table held at 20 kPa (mean
# |error| < 2 %, 99th percentile < 5 %), the specimen liquefied
# (sigma3' < 1 kPa) and sigma3 after it within 2 % (checkRealWater -loose)
add_test(NAME tutorial.undrainedTriaxial.realWaterLoose
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/undrainedTriaxial"
        "${scratch}/undrainedTriaxial.realWaterLoose" -realWaterLoose ${REAL_WATER_STRAIN})
set_tests_properties(tutorial.undrainedTriaxial.realWaterLoose PROPERTIES TIMEOUT 600)
# issue 18, k -> 0: seeds 1-3 of the tutorial's specimen with real water
# (Kf 2.1e9, k 1e-3, closed) and with constantVolume, to 0.5 %
# (undrainedTriaxial ./Allrun -realWaterSeeds): u per seed within 5 % of
# constantVolume's, the seeds' mean u and t within the constantVolume seeds'
# spread, sigma3 held within 2 % (checkRealWaterSeeds; the 10 % run is
# ./Allrun -realWaterSeeds, doc/meshDarcy.md "Real water against constantVolume")
add_test(NAME tutorial.undrainedTriaxial.realWaterSeeds
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/undrainedTriaxial"
        "${scratch}/undrainedTriaxial.realWaterSeeds" -realWaterSeeds 0.01)
set_tests_properties(tutorial.undrainedTriaxial.realWaterSeeds PROPERTIES TIMEOUT 600)
# water3: the axial plate stress-controlled with real water (skemptonB
# ./Allrun -oedometric: the loose specimen's top plate alone, 20 -> 22 kPa,
# closed): du/dsigma_top within 1 % of 1 at Kf 2.1e9, and no more DEM steps
# than with Kf 2.1e6 (checkOedometric)
add_test(NAME tutorial.skemptonB.oedometric
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/foam/runTutorial "${tutorials}/skemptonB" "${scratch}/skemptonB.oedometric"
        -oedometric)
set_tests_properties(tutorial.skemptonB.oedometric PROPERTIES TIMEOUT 300)
# okada (issue 22): tests/laboratory/testSpecimenWallRolling.cpp (found by
# addUnitTests above): generationWallRolling of the specimen generation.
