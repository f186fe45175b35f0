// Cell velocity from the face fluxes alone, after each pressure correction.
//
// interFoam's U = HbyA + rAU reconstruct(...) leaves the cell velocity free
// to carry modes the face fluxes do not see: a cell-to-cell pattern that
// nothing damps when the viscosity is small, excited at the walls of a
// rotating tank. Reconstructing U from the conservative (absolute) flux
// ties every cell velocity to its faces, so the pattern cannot form.
{
    const tmp<surfaceScalarField> tphiAbs(fvc::absolute(phi, U));

    U = fvc::reconstruct(tphiAbs());
    U.correctBoundaryConditions();
    fvOptions.correct(U);

    fvc::correctUf(Uf, U, tphiAbs());
}
