/*
 * dented.sl -- a displacement shader: a worn, dented surface. A fractal sum of
 * |0.5 - noise| over a fixed number of octaves, sharpened by cubing, gives the
 * depth of the dents; the normal is that of the surface pushed inward by that
 * depth, while P itself stays where it is (a bump: only N is written).
 *
 * Shows a displacement shader that writes only N, calculatenormal of a point that
 * is never stored back into P, noise in "shader" space over a uniform loop of
 * octaves, abs (a kink wherever noise crosses 0.5).
 *
 * Parameters: Km the depth scale, octaves how many octaves (each twice the
 * frequency and half the weight of the last), frequency the first octave's.
 */
displacement dented(float Km = 1, octaves = 6, frequency = 1)
{
    point Pshader = transform("shader", P);
    float depth = 0, f = frequency, i;
    for (i = 0; i < octaves; i += 1) {
        depth += abs(0.5 - noise(Pshader * f)) / f;
        f *= 2;
    }
    point Pdented = P - normalize(N) * depth * depth * depth * Km;
    N = calculatenormal(Pdented);
}
