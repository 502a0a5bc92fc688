/* Test surface reading the displaced P and N at the shifted points: Ci is the
 * normal of the (displaced) P by calculatenormal, Oi = Du(N). */
surface shiftedpn()
{
    normal Nc = normalize(calculatenormal(P));
    Ci = color(xcomp(Nc), ycomp(Nc), zcomp(Nc));
    vector dN = Du(N);
    Oi = color(xcomp(dN), ycomp(dN), zcomp(dN));
}
