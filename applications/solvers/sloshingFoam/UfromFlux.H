// Cell velocity from the face fluxes alone, after each pressure correction
// (velocityFromFlux yes; off by default, see tankFrame.H).
//
// interFoam's U = HbyA + rAU reconstruct(...) leaves the cell velocity free
// to carry modes the face fluxes do not see: a cell-to-cell pattern that
// nothing damps when the viscosity is small, excited at the walls of a
// rotating tank. Reconstructing U from the conservative (absolute) flux
// ties every cell velocity to its faces, so the pattern cannot form; but
// it is an average of the faces, applied at each correction, and it takes
// momentum out of a jet near a wall before the pressure stops it.
{
    const tmp<surfaceScalarField> tphiAbs(fvc::absolute(phi, U));

    U = fvc::reconstruct(tphiAbs());
    U.correctBoundaryConditions();
    fvOptions.correct(U);

    fvc::correctUf(Uf, U, tphiAbs());
}
