/*
 * noiseslope.sl -- the slope of a noise field as colour: red and green are the
 * derivatives of noise along u and v, blue the noise itself.
 *
 * Shows Du and Dv of noise directly, the case where the two derivative semantics
 * differ most: --deriv=dd (RenderMan's divided differences over the shading step)
 * and --deriv=ad (true derivatives by forward mode, through the runtime's gradient
 * of the noise polynomial).
 *
 * Parameters: frequency scales P before the noise, gain the slopes' contrast.
 */
surface noiseslope(float frequency = 4, gain = 0.05)
{
    point PP = transform("shader", P) * frequency;
    float n = noise(PP);
    Oi = Os;
    Ci = Os * color(0.5 + gain * Du(n), 0.5 + gain * Dv(n), n);
}
