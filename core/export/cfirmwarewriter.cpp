// SPDX-License-Identifier: GPL-3.0-or-later
#include "cfirmwarewriter.h"

#include "cpg/cpg.h"
#include "cpg/nonlinearcpg.h"
#include "cpg/parameterlayout.h"
#include "exporttext.h"

#include <cmath>
#include <cstddef>
#include <numbers>
#include <sstream>

namespace loco {

namespace {

// The API and the main() part are the same for every kind; only the state,
// the parameter tables and the step differ.
const char *const kApiComment =
    " * API (no allocation, no global state; one loco_gait_state per gait instance):\n"
    " *   loco_gait_state s;\n"
    " *   double targets[LOCO_GAIT_MODULES], measured[LOCO_GAIT_MODULES];\n"
    " *   loco_gait_init(&s, targets);                 t = 0: the targets to command first\n"
    " *   every control period dt (seconds), after reading the hinge angles:\n"
    " *   loco_gait_step(&s, dt, measured, targets);   advance by dt, new targets\n"
    " *   loco_gait_targets(&s, targets);              the current targets again\n"
    " *   loco_gait_module_count()                     LOCO_GAIT_MODULES\n"
    " * Angles are radians, module i at index i-1 (modules numbered in reading order of\n"
    " * the robot's grid). `measured` are the actual hinge angles, held constant over the\n"
    " * step; only fb-nonlinear uses them, and there NULL means \"the targets before the\n"
    " * step\" (a servo that tracks perfectly); the other kinds ignore them. out_targets\n"
    " * may be NULL. Step with the gait's dt (LOCO_GAIT_DT) to reproduce the simulator;\n"
    " * the nonlinear kinds are integrated with RK4, so other steps change them slightly.\n"
    " * Build: cc -std=c99 -O2 -c gait.c (link with -lm). With -DLOCO_GAIT_MAIN this file\n"
    " * is a program that prints \"t u1 ... um\" per step for SECONDS (default 10), feeding\n"
    " * the commanded angles back as measured ones.\n";

// Declared right after the state type, so a firmware project can copy them
// (with the state type) into a header.
const char *const kPrototypes = R"(
void loco_gait_init(loco_gait_state *s, double *out_targets);
void loco_gait_step(loco_gait_state *s, double dt, const double *measured, double *out_targets);
void loco_gait_targets(const loco_gait_state *s, double *out_targets);
size_t loco_gait_module_count(void);

)";

std::string table(const char *name, const std::vector<double> &values, std::size_t perLine)
{
    std::string text = "static const double " + std::string(name) + "[" + std::to_string(values.size()) + "] = {";
    for (std::size_t i = 0; i < values.size(); ++i) {
        text += i % perLine == 0 ? "\n    " : " ";
        text += roundTripNumber(values[i]);
        if (i + 1 < values.size())
            text += ',';
    }
    return text + "\n};\n";
}

void writeSine(std::ostringstream &out, std::size_t m, const std::vector<double> &p)
{
    using L = ParameterLayout;
    std::vector<double> f(m), a(m), phi(m);
    for (std::size_t i = 0; i < m; ++i) {
        f[i] = p[L::frequency(i)];
        a[i] = p[L::amplitude(i)];
        phi[i] = p[L::phase(i)];
    }
    out << "/* u_i(t) = A_i sin(2 pi f_i t + phi_i), in closed form at the accumulated time. */\n"
        << "typedef struct loco_gait_state {\n    double time;\n} loco_gait_state;\n" << kPrototypes
        << "/* f_i (Hz), A_i (rad), phi_i (rad) for modules 1..m. */\n"
        << table("loco_gait_f", f, 4) << table("loco_gait_amplitude", a, 4) << table("loco_gait_phase", phi, 4)
        << R"(
void loco_gait_targets(const loco_gait_state *s, double *out_targets)
{
    size_t i;
    if (out_targets == NULL)
        return;
    for (i = 0; i < LOCO_GAIT_MODULES; ++i)
        out_targets[i] = loco_gait_amplitude[i] * sin(2.0 * LOCO_GAIT_PI * loco_gait_f[i] * s->time + loco_gait_phase[i]);
}

void loco_gait_init(loco_gait_state *s, double *out_targets)
{
    s->time = 0.0;
    loco_gait_targets(s, out_targets);
}

void loco_gait_step(loco_gait_state *s, double dt, const double *measured, double *out_targets)
{
    (void)measured;
    s->time += dt;
    loco_gait_targets(s, out_targets);
}
)";
}

void writeNonlinear(std::ostringstream &out, std::size_t m, CpgKind kind, const std::vector<double> &p)
{
    const bool feedback = kind == CpgKind::FbNonlinear;
    const bool twoSided = kind == CpgKind::NonlinearTwoSided;
    const std::string convergence = roundTripNumber(NonlinearCpg::convergence(kind));
    const ParameterLayout layout(kind, m);
    std::vector<double> f(m), r(m), theta0(m), w(m * m, 0.0), phi(m * m, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
        f[i] = p[layout.frequency(i)];
        r[i] = p[layout.amplitude(i)];
        theta0[i] = p[layout.phase(i)];
    }
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < m; ++j)
            if (j != i) {
                w[i * m + j] = p[layout.weight(i, j)];
                if (layout.hasPhaseBiases())
                    phi[i * m + j] = p[layout.phaseBias(i, j)];
            }

    if (feedback)
        out << "/* dtheta_i/dt = 2 pi f_i + sum_j w_ij (measured_j - measured_i)\n";
    else
        out << "/* dtheta_i/dt = 2 pi f_i + sum_j w_ij r_j sin(theta_j - theta_i - phi_ij)\n";
    out << " * d2r_i/dt2 = a (a/4 (R_i - r_i) - dr_i/dt), a = " << convergence << ";  u_i = "
        << (twoSided ? "r_i cos theta_i" : "r_i (1 + cos theta_i)") << "\n"
        << " * r(0) = dr/dt(0) = 0, theta_i(0) = theta0_i; classic RK4 per step. */\n"
        << "#define LOCO_GAIT_STATE_SIZE (3 * LOCO_GAIT_MODULES)\n"
        << "#define LOCO_GAIT_CONVERGENCE " << convergence << "\n\n"
        << "typedef struct loco_gait_state {\n"
        << "    double time;\n"
        << "    double state[LOCO_GAIT_STATE_SIZE]; /* theta_1..m, r_1..m, dr_1..m */\n"
        << "    /* RK4 workspace, here rather than on a small firmware stack. */\n"
        << "    double k1[LOCO_GAIT_STATE_SIZE], k2[LOCO_GAIT_STATE_SIZE], k3[LOCO_GAIT_STATE_SIZE];\n"
        << "    double k4[LOCO_GAIT_STATE_SIZE], scratch[LOCO_GAIT_STATE_SIZE];\n";
    if (feedback)
        out << "    double phase_velocity[LOCO_GAIT_MODULES]; /* fixed over a step */\n"
            << "    double held[LOCO_GAIT_MODULES];           /* measured angles when NULL is passed */\n";
    out << "} loco_gait_state;\n" << kPrototypes
        << "/* f_i (Hz), R_i (rad), theta0_i (rad) for modules 1..m. */\n"
        << table("loco_gait_f", f, 4) << table("loco_gait_R", r, 4) << table("loco_gait_theta0", theta0, 4)
        << "/* w_ij, dense m x m row-major (row i = module i), zero diagonal. */\n"
        << table("loco_gait_w", w, m);
    if (!feedback)
        out << "/* phi_ij (rad), dense m x m row-major, zero diagonal. */\n" << table("loco_gait_phi", phi, m);

    out << "\nstatic void loco_gait_derivative(const loco_gait_state *s, const double *state, double *out)\n"
        << R"({
    const size_t m = LOCO_GAIT_MODULES;
    const double *theta = state;
    const double *r = theta + m;
    const double *dr = r + m;
    size_t i;
)";
    if (feedback) {
        out << R"(    for (i = 0; i < m; ++i) {
        out[i] = s->phase_velocity[i];
)";
    } else {
        out << R"(    size_t j;
    (void)s;
    for (i = 0; i < m; ++i) {
        double coupling = 0.0;
        const double *w = &loco_gait_w[i * m];
        const double *phi = &loco_gait_phi[i * m];
        for (j = 0; j < m; ++j)
            coupling += w[j] * r[j] * sin(theta[j] - theta[i] - phi[j]);
        out[i] = 2.0 * LOCO_GAIT_PI * loco_gait_f[i] + coupling;
)";
    }
    out << R"(        out[m + i] = dr[i];
        out[2 * m + i] = LOCO_GAIT_CONVERGENCE * (LOCO_GAIT_CONVERGENCE / 4.0 * (loco_gait_R[i] - r[i]) - dr[i]);
    }
}

void loco_gait_targets(const loco_gait_state *s, double *out_targets)
{
    size_t i;
    if (out_targets == NULL)
        return;
    for (i = 0; i < LOCO_GAIT_MODULES; ++i)
        out_targets[i] = )" << (twoSided ? "s->state[LOCO_GAIT_MODULES + i] * cos(s->state[i]);"
                                            : "s->state[LOCO_GAIT_MODULES + i] * (1.0 + cos(s->state[i]));")
        << R"(
}

void loco_gait_init(loco_gait_state *s, double *out_targets)
{
    size_t i;
    s->time = 0.0;
    for (i = 0; i < LOCO_GAIT_MODULES; ++i) {
        s->state[i] = loco_gait_theta0[i];
        s->state[LOCO_GAIT_MODULES + i] = 0.0;
        s->state[2 * LOCO_GAIT_MODULES + i] = 0.0;
    }
    loco_gait_targets(s, out_targets);
}

void loco_gait_step(loco_gait_state *s, double dt, const double *measured, double *out_targets)
{
    const size_t n = LOCO_GAIT_STATE_SIZE;
    const double half = 0.5 * dt;
    double sixth;
    size_t k;
)";
    if (feedback)
        out << R"(    size_t i, j;
    if (measured == NULL) {
        loco_gait_targets(s, s->held);
        measured = s->held;
    }
    for (i = 0; i < LOCO_GAIT_MODULES; ++i) {
        double coupling = 0.0;
        const double *w = &loco_gait_w[i * LOCO_GAIT_MODULES];
        for (j = 0; j < LOCO_GAIT_MODULES; ++j)
            coupling += w[j] * (measured[j] - measured[i]);
        s->phase_velocity[i] = 2.0 * LOCO_GAIT_PI * loco_gait_f[i] + coupling;
    }
)";
    else
        out << "    (void)measured;\n";
    out << R"(    loco_gait_derivative(s, s->state, s->k1);
    for (k = 0; k < n; ++k)
        s->scratch[k] = s->state[k] + half * s->k1[k];
    loco_gait_derivative(s, s->scratch, s->k2);
    for (k = 0; k < n; ++k)
        s->scratch[k] = s->state[k] + half * s->k2[k];
    loco_gait_derivative(s, s->scratch, s->k3);
    for (k = 0; k < n; ++k)
        s->scratch[k] = s->state[k] + dt * s->k3[k];
    loco_gait_derivative(s, s->scratch, s->k4);
    sixth = dt / 6.0;
    for (k = 0; k < n; ++k)
        s->state[k] += sixth * (s->k1[k] + 2.0 * s->k2[k] + 2.0 * s->k3[k] + s->k4[k]);
    s->time += dt;
    loco_gait_targets(s, out_targets);
}
)";
}

} // namespace

Result<std::string> gaitToC(const Gait &gait, const std::string &origin)
{
    if (gait.moduleCount < 1 || gait.parameters.size() != cpgParameterCount(gait.kind, gait.moduleCount))
        return Error{origin, 0, 0,
                     "the gait has " + std::to_string(gait.parameters.size()) + " parameters; a "
                         + std::string(cpgKindName(gait.kind)) + " CPG for " + std::to_string(gait.moduleCount)
                         + " modules needs " + std::to_string(cpgParameterCount(gait.kind, gait.moduleCount))};
    for (double value : gait.parameters)
        if (!std::isfinite(value))
            return Error{origin, 0, 0, "the gait has a parameter that is not a finite number"};
    if (!std::isfinite(gait.config.dt) || gait.config.dt <= 0)
        return Error{origin, 0, 0, "the gait's dt must be a positive number"};

    const auto m = static_cast<std::size_t>(gait.moduleCount);
    std::ostringstream out;
    out << "/*\n * LocoStudio gait firmware (docs/export.md): the gait's CPG in plain C99.\n"
        << " * Made by loco " << LOCO_VERSION << " from the gait " << commentSafe(origin) << "\n"
        << " * (made by " << commentSafe(gait.provenance.tool) << ", method \"" << commentSafe(gait.provenance.method)
        << "\"";
    if (gait.provenance.seed)
        out << ", seed " << *gait.provenance.seed;
    out << ").\n"
        << " * Organism: \"" << commentSafe(gait.organismName) << "\", " << gait.moduleCount << " modules, content hash\n"
        << " *   " << commentSafe(gait.organismHash) << "\n"
        << " * CPG: " << cpgKindName(gait.kind) << ", " << gait.parameters.size() << " parameters, dt "
        << roundTripNumber(gait.config.dt) << " s; task " << taskName(gait.task) << " over "
        << roundTripNumber(gait.duration) << " s, fitness "
        << (gait.fitness ? roundTripNumber(*gait.fitness) : std::string("not scored"));
    if (!gait.failures.toString().empty())
        out << ", failures " << commentSafe(gait.failures.toString());
    out << ".\n *\n" << kApiComment << " */\n"
        << "#include <math.h>\n#include <stddef.h>\n#include <stdint.h>\n\n"
        << "#define LOCO_GAIT_MODULES " << m << "\n"
        << "#define LOCO_GAIT_KIND \"" << cpgKindName(gait.kind) << "\"\n"
        << "#define LOCO_GAIT_DT " << roundTripNumber(gait.config.dt) << " /* s: the simulator's step */\n"
        << "#define LOCO_GAIT_ORGANISM_HASH \"" << gait.organismHash << "\"\n"
        << "#define LOCO_GAIT_PI " << roundTripNumber(std::numbers::pi) << "\n\n";
    if (gait.kind == CpgKind::Sine)
        writeSine(out, m, gait.parameters);
    else
        writeNonlinear(out, m, gait.kind, gait.parameters);

    out << R"(
size_t loco_gait_module_count(void)
{
    return LOCO_GAIT_MODULES;
}

#ifdef LOCO_GAIT_MAIN
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    const double seconds = argc > 1 ? strtod(argv[1], NULL) : 10.0;
    const long steps = seconds > 0 ? lround(seconds / LOCO_GAIT_DT) : 0;
    loco_gait_state s;
    double targets[LOCO_GAIT_MODULES], measured[LOCO_GAIT_MODULES];
    long n;
    size_t i;
    loco_gait_init(&s, targets);
    for (n = 0;; ++n) {
        printf("%.17g", s.time);
        for (i = 0; i < LOCO_GAIT_MODULES; ++i)
            printf(" %.17g", targets[i]);
        printf("\n");
        if (n == steps)
            break;
        for (i = 0; i < LOCO_GAIT_MODULES; ++i)
            measured[i] = targets[i];
        loco_gait_step(&s, LOCO_GAIT_DT, measured, targets);
    }
    return 0;
}
#endif
)";
    return out.str();
}

} // namespace loco
