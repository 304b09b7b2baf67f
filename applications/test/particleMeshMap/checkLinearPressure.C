// Test-particleMeshMap: (d) linear pressure
#include "particleMeshMapTest.H"

namespace pmmTest
{

void linearPressure(context& c)
{
Foam::fvMesh& mesh = c.mesh;
const Foam::Time& runTime = c.mesh.time();
const Foam::boundBox& bb = c.bb;
    const Foam::scalar h = c.h, hMax = c.hMax;
const bool uniformCells = c.uniformCells;
std::mt19937_64& rng = c.rng;

    // (d) Linear pressure field ---------------------------------------------
    Info<< nl << "(d) p = p0 + G.x" << nl;
    {
        const scalar p0 = 1e5;
        const vector G(300, -200, 1000);
        volScalarField p
        (
            IOobject("p", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
            mesh,
            dimensionedScalar(dimPressure, Zero),
            calculatedFvPatchScalarField::typeName
        );
        p.primitiveFieldRef() = p0 + (mesh.C().primitiveField() & G);
        forAll(p.boundaryField(), patchi)
        {
            p.boundaryFieldRef()[patchi] == p0 + (mesh.C().boundaryField()[patchi] & G);
        }

        volScalarField n
        (
            IOobject("porosity", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
            mesh,
            dimensionedScalar("n", dimless, 0.4),
            calculatedFvPatchScalarField::typeName
        );
        forAll(n, celli)
        {
            n[celli] = 0.3 + 0.2*(mesh.C()[celli].x() - bb.min().x())/bb.span().x();
        }

        // Interior particles (cells not touching the boundary)
        const scalar r = 0.3*h;
        dem::Particles particles = randomParticles(mesh, rng, 40, r, 1.5*hMax);

        // Two cells with n outside [0, maxPorosity]: clamped to 0.9 and 0
        particleMeshMap cellMap(mesh, mapDict("cellCentre", "darcy", "cell"));
        std::vector<double> ppCell;
        cellMap.particlePressure(p, particles, ppCell);   // locates the centres
        meshSearch search(mesh);
        const label cellHigh = search.findCell(toFoam(particles.x[0]));
        const label cellLow = search.findCell(toFoam(particles.x[1]));
        n[cellHigh] = 0.99;
        n[cellLow] = -0.2;

        for (const word& interp : wordList({"cell", "cellPoint", "faceGradient"}))
        {
            for (const word& model : wordList({"darcy", "buoyancy", "none"}))
            {
                particleMeshMap map(mesh, mapDict("subParticle", model, interp));
                std::vector<dem::Vec3> F;
                map.fluidForces(p, n, particles, F);
                scalar err = 0;
                for (std::size_t i = 0; i < particles.size(); ++i)
                {
                    const label celli = search.findCell(toFoam(particles.x[i]));
                    const scalar nc = min(max(n[celli], 0.0), 0.9);
                    const scalar factor =
                        model == "darcy" ? 1/(1 - nc) : (model == "buoyancy" ? 1 : 0);
                    const vector Fexp = -sphereVolume(particles.radius[i])*factor*G;
                    const scalar scale = sphereVolume(particles.radius[i])*mag(G);
                    err = max(err, mag(toFoam(F[i]) - Fexp)/scale);
                }
                check
                (
                    err < 1e-6,
                    "force " + model + ", " + interp + " (max |F - F_exact|/(V_p |G|))",
                    err, 1e-6
                );
            }

            // addParticleForces adds to the accumulator
            {
                particleMeshMap map(mesh, mapDict("subParticle", "buoyancy", interp));
                dem::Particles copy = particles;
                copy.force[2] = dem::Vec3(1, 2, 3);
                map.addParticleForces(p, n, copy);
                const vector expected =
                    vector(1, 2, 3) - sphereVolume(copy.radius[2])*G;
                const scalar err = mag(toFoam(copy.force[2]) - expected)/mag(expected);
                check(err < 1e-6, "addParticleForces adds F, " + word(interp) + " (relative)", err, 1e-6);
            }

            // Pressure at the centres
            {
                particleMeshMap map(mesh, mapDict("subParticle", "darcy", interp));
                std::vector<double> pp;
                map.particlePressure(p, particles, pp);
                scalar err = 0;
                for (std::size_t i = 0; i < particles.size(); ++i)
                {
                    const point x = toFoam(particles.x[i]);
                    const point xRef =
                        word(interp) == "cell" ? mesh.C()[search.findCell(x)] : x;
                    err = max(err, mag(pp[i] - (p0 + (G & xRef)))/(mag(G)*h));
                }
                // cellPoint (also faceGradient's p) is exact for a linear field only where the
                // inverse-distance point weights are symmetric (uniform cells)
                const scalar tol = (word(interp) != "cell" && !uniformCells) ? 0.02 : 1e-6;
                check
                (
                    err < tol,
                    "particlePressure, " + word(interp) + " (max |p - p_exact|/(|G| h))",
                    err, tol
                );
            }
        }

        // The odd-even mode p = +-1 from cell to cell along x, which the
        // central gradient fvc::grad (and so cellPoint) does not see:
        // faceGradient interpolates the face-normal gradients linearly
        // between the two x faces, g_x = (2 s/hx)(1 - 2 xi), s = p of the
        // cell, xi the fraction of the cell's width from its -x face
        bool axisAligned = true;       // every face normal along an axis
        for (const vector& S : mesh.faceAreas())
        {
            axisAligned = axisAligned && cmptMax(cmptMag(S)) > (1 - 1e-12)*mag(S);
        }
        if (uniformCells && axisAligned)
        {
            const scalar hx = bb.span().x()/std::round(bb.span().x()/h);
            volScalarField pOddEven("pOddEven", 0*p);
            forAll(pOddEven, celli)
            {
                const label ix = std::lround((mesh.C()[celli].x() - bb.min().x())/hx - 0.5);
                pOddEven[celli] = (ix % 2 == 0) ? 1 : -1;
            }
            pOddEven.correctBoundaryConditions();
            // Particles at a quarter of an interior cell's width from its -x
            // face, two cells away from the boundary (whose values are 0)
            dem::Particles quarter;
            std::vector<scalar> sign;
            for (std::size_t i = 0; i < particles.size(); ++i)
            {
                const point x = toFoam(particles.x[i]);
                const vector toMin = x - bb.min(), toMax = bb.max() - x;
                if (min(cmptMin(toMin), cmptMin(toMax)) < 2.5*hMax) continue;
                const label celli = search.findCell(x);
                dem::Vec3 xq = particles.x[i];
                xq.x() = mesh.C()[celli].x() - 0.25*hx;
                quarter.add(xq, particles.radius[i], 2650);
                sign.push_back(pOddEven[celli]);
            }
            particleMeshMap faceMap(mesh, mapDict("subParticle", "buoyancy", "faceGradient"));
            particleMeshMap pointMap(mesh, mapDict("subParticle", "buoyancy", "cellPoint"));
            std::vector<dem::Vec3> Fface, Fpoint;
            faceMap.fluidForces(pOddEven, n, quarter, Fface);
            pointMap.fluidForces(pOddEven, n, quarter, Fpoint);
            scalar errFace = 0, maxPoint = 0;
            for (std::size_t i = 0; i < quarter.size(); ++i)
            {
                const scalar scale = sphereVolume(quarter.radius[i])*2/hx;
                const vector Fexp(-sphereVolume(quarter.radius[i])*(2*sign[i]/hx)*0.5, 0, 0);
                errFace = max(errFace, mag(toFoam(Fface[i]) - Fexp)/scale);
                maxPoint = max(maxPoint, mag(toFoam(Fpoint[i]))/scale);
            }
            check(quarter.size() > 0, "odd-even p: interior particles (count)", quarter.size(), 1);
            check(errFace < 1e-9, "odd-even p: faceGradient force = -V_p (2 s/hx)(1 - 2 xi) at xi = 1/4 (max error/(V_p 2/hx))", errFace, 1e-9);
            check(maxPoint < 1e-9, "odd-even p: cellPoint force is blind to it (max |F|/(V_p 2/hx))", maxPoint, 1e-9);
        }

        // patchForce on the axis-aligned rectangular patches
        volScalarField pUniform("pUniform", 0*p + dimensionedScalar("p0", dimPressure, p0));
        forAll(mesh.boundaryMesh(), patchi)
        {
            const polyPatch& pp = mesh.boundaryMesh()[patchi];
            const vectorField nf(pp.faceAreas()/mag(pp.faceAreas()));
            for (direction k = 0; k < 3; ++k)
            {
                if (min(mag(nf.component(k))) < 1 - 1e-12)
                {
                    continue;
                }
                const pointField& pts = pp.localPoints();
                const boundBox pb(pts);
                const direction i1 = (k + 1) % 3, i2 = (k + 2) % 3;
                const scalar A = pb.span()[i1]*pb.span()[i2];
                vector nOut(Zero);
                nOut[k] = mag(pb.min()[k] - bb.max()[k]) < 1e-12 ? 1 : -1;

                const vector Fu = particleMeshMap::patchForce(pUniform, patchi);
                const scalar erru = mag(Fu - p0*A*nOut)/(p0*A);
                check(erru < 1e-12, "patchForce uniform p on " + pp.name() + " (relative)", erru, 1e-12);

                const vector Fl = particleMeshMap::patchForce(p, patchi);
                const scalar pMean = p0 + (G & pb.centre());
                const scalar errl = mag(Fl - pMean*A*nOut)/(pMean*A);
                check(errl < 1e-12, "patchForce linear p on " + pp.name() + " (relative)", errl, 1e-12);
            }
        }
    }
}

} // End namespace pmmTest
