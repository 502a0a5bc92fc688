/* loopderiv.sl -- derivatives of values carried by loops, for loop-derivative.test:
 * o1 = sum over i < 3 of Du(x_i), x_i = s 2^(i+1) carried by a uniform loop;
 * o2 = Dv(y) after a loop on a varying condition (each point's own trip count);
 * o3 = sum of Dv(y_k) inside that loop (the shifted point's state advances only
 * while its own condition holds, passes/DerivativeExpansion.h). */
surface loopderiv(output varying float o1 = 0, o2 = 0, o3 = 0) {
    float x = s, i;
    for (i = 0; i < 3; i += 1) {
        x = x * 2;
        o1 += Du(x);
    }
    float y = t + 0.1;
    while (y < 1.5) {
        y = y * 2 + s;
        o3 += Dv(y);
    }
    o2 = Dv(y);
    Ci = o1 + o2 + o3;
}
