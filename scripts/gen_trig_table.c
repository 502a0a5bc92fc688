/* gen_trig_table.c -- writes the constants of slrt/trig.h and the table of src/trig.c
 * with MPFR (400 bits): the Cody-Waite split of h = pi/256 into H1 (31 significant bits)
 * and H2 (53), the size of the remainder H3, 256/pi rounded, and {sin(k h), cos(k h)}
 * for k = 0..511 correctly rounded (the exact zeros at k = 0, 128, 256, 384 written as
 * 0).
 *
 * Build and run: cc scripts/gen_trig_table.c -o gen_trig_table -lmpfr -lgmp -lm
 * The unit test TrigKernel.TableIsCorrectlyRounded checks the table in the library
 * against MPFR, so a hand edit cannot go unnoticed.
 */
#include <math.h>
#include <mpfr.h>
#include <stdio.h>

/* v rounded to nearest with n significant bits */
static double roundBits(mpfr_t v, int n) {
  mpfr_t t;
  double d;
  mpfr_init2(t, n);
  mpfr_set(t, v, MPFR_RNDN);
  d = mpfr_get_d(t, MPFR_RNDN);
  mpfr_clear(t);
  return d;
}

int main(void) {
  mpfr_t h, rest, t, s, c;
  double H1, H2;
  int k;
  mpfr_set_default_prec(400);
  mpfr_inits(h, rest, t, s, c, (mpfr_ptr)0);
  mpfr_const_pi(h, MPFR_RNDN);
  mpfr_div_ui(h, h, 256, MPFR_RNDN);
  H1 = roundBits(h, 31);
  mpfr_sub_d(rest, h, H1, MPFR_RNDN);
  H2 = mpfr_get_d(rest, MPFR_RNDN);
  mpfr_sub_d(rest, rest, H2, MPFR_RNDN);
  printf("/* H1 = %a, H2 = %a, |H3| = %a (2^%.2f) */\n", H1, H2,
         fabs(mpfr_get_d(rest, MPFR_RNDN)), log2(fabs(mpfr_get_d(rest, MPFR_RNDN))));
  mpfr_ui_div(t, 1, h, MPFR_RNDN);
  printf("/* InvH = %a */\n", mpfr_get_d(t, MPFR_RNDN));
  printf("const double slrt_sincos_tab[512][2] = {\n");
  for (k = 0; k < 512; ++k) {
    double sd, cd;
    mpfr_mul_ui(t, h, (unsigned long)k, MPFR_RNDN);
    mpfr_sin_cos(s, c, t, MPFR_RNDN);
    sd = (k % 256 == 0) ? 0.0 : mpfr_get_d(s, MPFR_RNDN);
    cd = (k % 256 == 128) ? 0.0 : mpfr_get_d(c, MPFR_RNDN);
    printf("    {%a, %a},\n", sd, cd);
  }
  printf("};\n");
  mpfr_clears(h, rest, t, s, c, (mpfr_ptr)0);
  return 0;
}
