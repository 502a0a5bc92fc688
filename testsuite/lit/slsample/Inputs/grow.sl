/* Test displacement: P moves out by `amount` along the unit normal; N is
 * recomputed (on the unit sphere, a sphere of radius 1 + amount). */
displacement grow(float amount = 0.25)
{
    P += amount * normalize(N);
    N = calculatenormal(P);
}
