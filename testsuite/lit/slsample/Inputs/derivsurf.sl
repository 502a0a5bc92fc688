/* A surface that takes divided differences of L and Cl inside illuminance
   (issue 20): the light's values at the shifted points, not 0. */
surface derivsurf()
{
    Ci = 0;
    illuminance(P) {
        Ci += color(Du(xcomp(L)), Dv(zcomp(L)), Du(comp(Cl, 0)));
    }
    Oi = 1;
}
