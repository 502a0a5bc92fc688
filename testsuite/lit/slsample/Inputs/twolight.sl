/* Two cone-limited illuminate statements (issue 20): over an area, L must contain
   the L of the last statement that admits each point, not the last that may. */
light twolight(float intensity = 25; point from = point(-4, -4, 2);
               point from2 = point(4, -4, -2))
{
    illuminate(from, point(0, 0, 0) - from, 0.15) { Cl = intensity / (L . L); }
    illuminate(from2, point(0, 0, 0) - from2, 0.15) { Cl = color(0, 0, 1) * intensity / (L . L); }
}
