/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * analysis against the time domain: gw_linear_response equals gw_sim runs of
 * the LINEAR model (and of the FULL model at small precession, its
 * small-amplitude limit) within 1e-3 in mean power, pitch and precession
 * amplitude; in an irregular JONSWAP sea the LINEAR time-domain mean power
 * equals the frequency-domain sum gw_linear_sea_power within 3 %, and equals
 * the exact finite-window average of the steady response (cross terms
 * included, computed here in closed form) much more tightly. The expected
 * sampling error of the 3 % comparison (random phases) is computed and must
 * be small, so the check is statistically sound.
 */
#include "gw_test.h"
#include "gw_paper.h"

#include <complex.h>
#include <math.h>
#include <string.h>
#include <gyrowec/analysis.h>
#include <gyrowec/sea.h>
#include <gyrowec/sim.h>

#define PI 3.14159265358979323846

static const double NUM[4] = {6.3731e4, 1.4265e5, 9.8207e4, 0.0};
static const double DEN[5] = {1.0, 8.1557, 26.2967, 51.6648, 34.5994};

static double complex k_poly(double w)
{
    double complex s = I * w, n = 0, d = 0;
    for (int i = 0; i < 4; ++i) n = n * s + NUM[i];
    for (int i = 0; i < 5; ++i) d = d * s + DEN[i];
    return n / d;
}

/* the paper's hull with the kernel in controllable canonical form (tests/support/gw_paper.h) */
static gw_hull_params paper_hull(void)
{
    gw_hull_params h;
    gw_paper_hull_canonical(&h);
    return h;
}

static gw_gyro_params paper_gyro(gw_gyro_model m)
{
    gw_gyro_params g;
    gw_gyro_params_init(&g);
    g.spin_inertia = 3.07;
    g.transverse_inertia = 1.53;
    g.spin_speed = 2400.0 * 2 * PI / 60.0;
    g.model = m;
    return g;
}

/* Run a regular wave; steady statistics over the last `periods` periods, with
 * dt = T / 200 so the window is whole periods exactly. */
typedef struct td {
    double mean_power, pitch_amp, precession_amp;
} td;

static void track(double y, double *hi, double *lo)
{
    if (y > *hi) *hi = y;
    if (y < *lo) *lo = y;
}

static td run_regular(const gw_hull_params *h, const gw_gyro_params *g, const gw_pto_params *p,
                      double w, double f, double t_total, int periods)
{
    const int per_period = 400;
    gw_sim_params sp;
    gw_sim_params_init(&sp);
    sp.dt = 2 * PI / w / per_period;
    gw_wave_component c = {f, w, 0.3};
    gw_wave wave = {1, &c};
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&sp, h, g, p, &wave, &s));
    size_t nwin = (size_t)periods * per_period;
    size_t ntot = (size_t)ceil(t_total / sp.dt);
    gw_assert_ok(gw_sim_step(s, ntot - nwin));
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, e1 = {.struct_size = sizeof(gw_sim_energy)};
    gw_sim_state x = {.struct_size = sizeof(gw_sim_state)};
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    double dhi = -1e300, dlo = 1e300, ehi = -1e300, elo = 1e300;
    for (size_t k = 0; k < nwin; ++k) {
        gw_assert_ok(gw_sim_step(s, 1));
        gw_assert_ok(gw_sim_get_state(s, &x));
        track(x.pitch, &dhi, &dlo);
        track(x.precession, &ehi, &elo);
    }
    gw_assert_ok(gw_sim_get_energy(s, &e1));
    gw_sim_free(s);
    /* 400 samples a period: the sampled extremes are within (pi/400)^2/2 = 3e-5 of the peaks */
    td r = {(e1.pto_energy - e0.pto_energy) / (nwin * sp.dt), 0.5 * (dhi - dlo), 0.5 * (ehi - elo)};
    return r;
}

static gw_pto_params pto(double k, double c)
{
    gw_pto_params p;
    gw_pto_params_init(&p);
    p.stiffness = k, p.damping = c;
    return p;
}

static void regular_wave_linear_and_small_amplitude_full(void **state)
{
    (void)state;
    gw_hull_params h = paper_hull();
    const double ws[] = {2.5, 4.31, 6.0};
    const double cs[] = {40.0, 300.0};
    const gw_gyro_model models[] = {GW_GYRO_LINEAR, GW_GYRO_FULL};
    for (int m = 0; m < 2; ++m)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 2; ++b)
                for (int kk = 0; kk < 2; ++kk) {
                    gw_gyro_params g = paper_gyro(models[m]);
                    double w = ws[a];
                    double k = kk ? 3.07 * w * w : 1.53 * w * w; /* paper's J w^2, resonant */
                    gw_pto_params p = pto(k, cs[b]);
                    /* LINEAR: the paper's moment; FULL: small enough for eps0 ~ 0.5 deg */
                    gw_linear_result lin = {.struct_size = sizeof(gw_linear_result)};
                    double f = 9434.0;
                    gw_assert_ok(gw_linear_response(&h, &g, &p, w, f, &lin));
                    if (models[m] == GW_GYRO_FULL) {
                        f *= 0.01 / lin.precession_amp;
                        gw_assert_ok(gw_linear_response(&h, &g, &p, w, f, &lin));
                    }
                    td t = run_regular(&h, &g, &p, w, f, 80.0, 20);
                    gw_assert_near(t.mean_power, lin.mean_power, 1e-3, 0.0);
                    gw_assert_near(t.pitch_amp, lin.pitch_amp, 1e-3, 0.0);
                    gw_assert_near(t.precession_amp, lin.precession_amp, 1e-3, 0.0);
                }
}

static void full_model_departs_at_large_precession(void **state)
{
    (void)state;
    /* The paper's case (eps0 ~ 90 deg linear): the FULL model absorbs less than the
       linear theory predicts and precesses less; the describing-function rule lies
       between. This is a property of the physics, checked so the linear theory is not
       mistaken for the nonlinear answer. */
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro(GW_GYRO_FULL);
    gw_pto_params p = pto(57.02, 40.0);
    gw_linear_result lin = {.struct_size = sizeof(gw_linear_result)}, df = {.struct_size = sizeof(gw_linear_result)};
    gw_assert_ok(gw_linear_response(&h, &g, &p, 4.31, 9434.0, &lin));
    gw_assert_ok(gw_linear_response_df(&h, &g, &p, 4.31, 9434.0, &df));
    td t = run_regular(&h, &g, &p, 4.31, 9434.0, 100.0, 20);
    assert_true(t.mean_power < df.mean_power && df.mean_power < lin.mean_power);
    assert_true(t.precession_amp < lin.precession_amp);
    assert_true(t.pitch_amp > lin.pitch_amp); /* less reaction on the hull */
}

/* Steady precession-rate phasor U (eps' = Re{U e^{jwt}}) for a component
 * F e^{j phase}, from the gyrator equations (independent of lib/analysis). */
static double complex rate_phasor(double w, double complex F, double k, double c)
{
    const double H = 3.07 * 2400.0 * 2 * PI / 60.0;
    double complex zh = I * w * (5418.0 + 4453.64 + 1.53) + k_poly(w) + 176604.0 / (I * w);
    double complex zp = c + I * (w * 1.53 - k / w);
    return -H * F / (zh * zp + H * H);
}

static void irregular_sea_time_domain_equals_frequency_domain(void **state)
{
    (void)state;
    gw_hull_params h = paper_hull();
    gw_gyro_params g = paper_gyro(GW_GYRO_LINEAR);
    const double wp = 4.31, xmag = 9434.0; /* |X| = 9434 N m per m, flat (docs/analysis.md) */
    gw_sea_params sp;
    gw_sea_params_init(&sp);
    sp.spectrum = GW_SPECTRUM_JONSWAP;
    sp.hs = 0.5;
    sp.tp = 2 * PI / wp;
    sp.components = 50;
    sp.omega_min = 2.5, sp.omega_max = 8.0;
    sp.seed = 2024;
    static gw_wave_component comp[50];
    gw_wave wave;
    gw_assert_ok(gw_sea_wave(&sp, NULL, comp, 50, &wave));
    for (size_t i = 0; i < 50; ++i) comp[i].amplitude *= xmag;
    gw_pto_params p = pto(1.53 * wp * wp, 50.0);

    double fd;
    gw_assert_ok(gw_linear_sea_power(&h, &g, &p, &wave, &fd));

    /* time domain: 100 s of transient, then a record of T = 1500 s */
    const double dt = 0.01, t_skip = 100.0, T = 1500.0;
    gw_sim_params simp;
    gw_sim_params_init(&simp);
    simp.dt = dt;
    gw_sim *s = NULL;
    gw_assert_ok(gw_sim_create(&simp, &h, &g, &p, &wave, &s));
    size_t n0 = (size_t)llround(t_skip / dt), n1 = (size_t)llround(T / dt);
    gw_sim_energy e0 = {.struct_size = sizeof(gw_sim_energy)}, e1 = {.struct_size = sizeof(gw_sim_energy)};
    gw_assert_ok(gw_sim_step(s, n0));
    gw_assert_ok(gw_sim_get_energy(s, &e0));
    gw_assert_ok(gw_sim_step(s, n1));
    gw_assert_ok(gw_sim_get_energy(s, &e1));
    gw_sim_free(s);
    double tdm = (e1.pto_energy - e0.pto_energy) / (n1 * dt);

    /* exact average of the steady shaft power over [a, b]:
       (k/2)(eps(b)^2 - eps(a)^2)/(b-a) + c <eps'^2>, eps' = sum Re{U_i e^{j w_i t}} */
    const double a = n0 * dt, b = (n0 + n1) * dt, k = p.stiffness, c = p.damping;
    double complex U[50];
    double pi_fd[50], sum_fd = 0.0;
    for (int i = 0; i < 50; ++i) {
        U[i] = rate_phasor(comp[i].omega, comp[i].amplitude * cexp(I * comp[i].phase), k, c);
        pi_fd[i] = 0.5 * c * creal(U[i] * conj(U[i]));
        sum_fd += pi_fd[i];
    }
    gw_assert_near(sum_fd, fd, 1e-10, 0.0); /* the library's FD sum */
    double ed2 = 0.0, ea = 0.0, eb = 0.0, var_pred = 0.0;
    for (int i = 0; i < 50; ++i) {
        double wi = comp[i].omega;
        ea += creal(U[i] / (I * wi) * cexp(I * wi * a));
        eb += creal(U[i] / (I * wi) * cexp(I * wi * b));
        for (int j = 0; j < 50; ++j) {
            double wj = comp[j].omega;
            /* Re(A)Re(B) = (Re(A B) + Re(A B*))/2 */
            double complex sum = U[i] * U[j], dif = U[i] * conj(U[j]);
            double ws = wi + wj, wd = wi - wj;
            double complex is = (cexp(I * ws * b) - cexp(I * ws * a)) / (I * ws);
            double complex id = i == j ? (b - a) : (cexp(I * wd * b) - cexp(I * wd * a)) / (I * wd);
            ed2 += 0.5 * creal(sum * is + dif * id);
            if (j > i) { /* random-phase variance of the cross term's window average */
                double sinc = fabs(sin(0.5 * wd * (b - a)) / (0.5 * wd * (b - a)));
                double amp = 2.0 * sqrt(pi_fd[i] * pi_fd[j]) * sinc;
                var_pred += 0.5 * amp * amp;
            }
        }
    }
    double exact = (0.5 * k * (eb * eb - ea * ea) + c * ed2) / (b - a);
    double sigma = sqrt(var_pred) / fd;
    print_message("irregular sea: FD %.4f W, TD %.4f W, exact window %.4f W, "
                  "expected sampling error %.3f %%\n", fd, tdm, exact, 100 * sigma);
    /* statistically sound: 3 % is more than 5 expected standard deviations */
    assert_true(sigma < 0.006);
    gw_assert_near(tdm, fd, 0.03, 0.0);
    /* and the simulation reproduces the exact finite-record value (transient decayed,
       RK4 error at w dt <= 0.08) */
    gw_assert_near(tdm, exact, 2e-4, 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(regular_wave_linear_and_small_amplitude_full),
        cmocka_unit_test(full_model_departs_at_large_precession),
        cmocka_unit_test(irregular_sea_time_domain_equals_frequency_domain),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
