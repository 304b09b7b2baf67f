# YADE's DEM-PFV coupled step on a specimen of the tutorial's size (issue 17:
# "the coupled step at couplingInterval 1 at least 3x faster than YADE's").
# Run by benchmarks/coupledStep/yadeStep (yade -n -x this file [balls] [steps]).
#
# ~480 balls in a 0.1 x 0.2 x 0.1 m box (YADE's triaxial cell has six walls,
# the tutorial a cylinder), isotropically consolidated to 20 kPa by the
# TriaxialStressController, then sheared along y at constant rate with the
# lateral stress held: `steps` DEM steps dry (FlowEngine dead) and `steps`
# with FlowEngine (PFV: a pressure solve every DEM step, the triangulation
# rebuilt every meshUpdateInterval steps; Cholmod, useSolver 3, as YADE's
# examples/FluidCouplingPFV; top drained, other walls impermeable, a
# compressible fluid). Printed: `yade.<name>: value unit` lines, CPU time
# (time.process_time) per DEM step of each part.
import sys, time
from yade import pack

args = [a for a in sys.argv[1:]]
nBalls = int(args[0]) if len(args) > 0 else 480
steps = int(args[1]) if len(args) > 1 else 2000
young = 5e7
mn, mx = Vector3(0, 0, 0), Vector3(0.1, 0.2, 0.1)
O.materials.append(FrictMat(young=young, poisson=0.25, frictionAngle=radians(30), density=2650, label='spheres'))
O.materials.append(FrictMat(young=young, poisson=0.25, frictionAngle=0, density=0, label='walls'))
O.bodies.append(aabbWalls([mn, mx], thickness=0, material='walls'))
sp = pack.SpherePack()
sp.makeCloud(mn, mx, -1, 0.3, nBalls, False, 0.95, seed=1)
sp.toSimulation(material='spheres')
balls = sum(1 for b in O.bodies if isinstance(b.shape, Sphere))

triax = TriaxialStressController(maxMultiplier=1. + 2e4/young, finalMaxMultiplier=1. + 2e3/young,
                                 thickness=0, stressMask=7, internalCompaction=True)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                    [Ip2_FrictMat_FrictMat_FrictPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack()]),
    FlowEngine(dead=1, label="flow"),
    GlobalStiffnessTimeStepper(active=1, timeStepUpdateInterval=100, timestepSafetyCoefficient=0.8),
    triax,
    NewtonIntegrator(damping=0.2),
]
triax.goal1 = triax.goal2 = triax.goal3 = -20000
t0 = time.process_time()
consolidation = 0
while True:
    O.run(1000, True)
    consolidation += 1000
    if unbalancedForce() < 0.01 and abs(-20000 - triax.meanStress)/20000 < 0.01:
        break
    if consolidation >= 200000:
        break
tConsolidation = time.process_time() - t0

# The shear: y at constant strain rate, x and z at 20 kPa
triax.internalCompaction = False
triax.stressMask = 5
triax.goal2 = -0.01
triax.goal1 = triax.goal3 = -20000
O.dynDt = False

def timed(n):
    t = time.process_time()
    O.run(n, True)
    return (time.process_time() - t)/n

O.run(100, True)
dry = timed(steps)

flow.dead = 0
flow.defTolerance = 0.3
flow.meshUpdateInterval = 200
flow.useSolver = 3
flow.permeabilityFactor = 1
flow.viscosity = 1e-3
flow.fluidBulkModulus = 2.1e6
flow.bndCondIsPressure = [0, 0, 0, 1, 0, 0]
flow.bndCondValue = [0, 0, 0, 0, 0, 0]
flow.boundaryUseMaxMin = [0, 0, 0, 0, 0, 0]
O.run(10, True)   # the first triangulation and factorisation
coupled = timed(steps)

print("yade.balls: %d" % balls)
print("yade.poreCells: %d" % flow.nCells())
print("yade.deltaT: %.4g s" % O.dt)
print("yade.consolidationSteps: %d" % consolidation)
print("yade.cpu.consolidation: %.4g s" % tConsolidation)
print("yade.steps: %d" % steps)
print("yade.cpu.dryStep: %.4g s" % dry)
print("yade.cpu.coupledStep: %.4g s" % coupled)
print("yade.coupledOverDry: %.4g" % (coupled/dry))
sys.stdout.flush()
O.exitNoBacktrace()
