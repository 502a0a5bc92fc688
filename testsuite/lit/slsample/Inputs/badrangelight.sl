/* A light shader that compiles in point mode but not in IA or AA: its cone angle
 * varies with the surface point (slc: "a varying light cone angle is not
 * supported"). Used by the range-light error tests. */
light badrangelight(float intensity = 1; point from = point (-4, -4, 2))
{
    float angle = 0.05 + 0.01 * length(Ps);
    illuminate(from, vector (1, 1, -0.5), angle)
        Cl = intensity;
}
