/* Test surface: Ci = P, Oi = normalize(N) (the displaced globals, for the
 * displacement tests). */
surface showpn()
{
    Ci = color(xcomp(P), ycomp(P), zcomp(P));
    normal Nn = normalize(N);
    Oi = color(xcomp(Nn), ycomp(Nn), zcomp(Nn));
}
