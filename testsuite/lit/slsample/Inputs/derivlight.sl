/* A light whose colour is made of derivatives (issue 20): Du of Ps's x, Dv of
   Ps's y, and Du of |L| (L = Ps - from inside illuminate). */
light derivlight(point from = point(-4, -4, 2))
{
    illuminate(from) {
        Cl = color(Du(xcomp(Ps)), Dv(ycomp(Ps)), Du(length(L)));
    }
}
