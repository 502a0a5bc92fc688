light lvif(point from = point(-4, -4, 2))
{
    if (zcomp(Ps) > 0)
        illuminate(from) { Cl = 1; }
}
