// cascade_test.cpp - the inner loop of eq. (20)/(29): Theorem 1's identity
// u_N = Phi, the model-mismatch matrix H of eq. (34), and the zero-dynamics
// diagonal a_ii = v_{i-1,r}/Lh_i of eq. (26).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "chain_fixtures.hpp"

extern "C" {
#include "nsnt/cascade.h"
#include "nsnt/kinematics.h"
}

namespace {

using nsnt_test::Mat2d;

// Returns ||J^_1^-1 ... J^_N^-1||_2 in double: the gain of the inner loop.
double inverse_product_norm(const nsnt_chain_t &c, const float *beta)
{
    Mat2d p{1, 0, 0, 1};
    for (uint16_t i = 0; i < c.n_trailers; ++i) {
        p = nsnt_test::mul(p, nsnt_test::to_d(nsnt_J_inv(c.L_m[i], c.Lh_m[i], beta[i])));
    }
    return nsnt_test::norm2(p);
}

// Returns u_N of the true chain when the controller (model) commands phi.
nsnt_twist_t closed_inner_loop(const nsnt_chain_t &truth, const nsnt_chain_t &model, const float *beta,
                               nsnt_twist_t phi)
{
    nsnt_twist_t u[NSNT_MAX_TRAILERS + 1];
    nsnt_chain_propagate(&truth, beta, nsnt_cascade(&model, beta, phi), u);
    return u[truth.n_trailers];
}

TEST(Cascade, PreparedCascadeAndPropagationMatchThePaperMatricesInDouble)
{
    // The prepared forms (constants at init, the joints' sine and cosine
    // given) against J_i and J_i^-1 of eq. (3)-(4) written out in double,
    // and Theorem 1 through both: propagating the cascade's u_0 gives phi.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> angle(-1.2f, 1.2f);
    for (int trial = 0; trial < 200; ++trial) {
        // Up to six trailers with L/|Lh| <= 2.5: an inverse product below
        // 250, so that float rounding stays far below the tolerances.
        const uint16_t n = static_cast<uint16_t>(1 + trial % 6);
        const nsnt_chain_t c = nsnt_test::random_chain(rng, n, (trial % 2) ? 1.0f : -1.0f, 0.4f, 0.9f);
        float beta[NSNT_MAX_TRAILERS];
        nsnt_sincos_t sc[NSNT_MAX_TRAILERS];
        for (uint16_t i = 0; i < n; ++i) {
            beta[i] = angle(rng);
        }
        nsnt_sincosf_array(beta, sc, n);
        nsnt_chain_coeffs_t k;
        nsnt_chain_coeffs_init(&c, &k);
        const nsnt_twist_t phi{0.3f, -0.2f};
        nsnt_twist_t u[NSNT_MAX_TRAILERS + 1];
        nsnt_cascade_chain_sc(&k, sc, phi, u);
        double w = phi.omega_radps, v = phi.v_mps;
        for (uint16_t i = n; i > 0; --i) {
            const double L = c.L_m[i - 1], Lh = c.Lh_m[i - 1], b = beta[i - 1];
            const double w_prev = -(L / Lh) * std::cos(b) * w + std::sin(b) / Lh * v;
            const double v_prev = L * std::sin(b) * w + std::cos(b) * v;
            w = w_prev;
            v = v_prev;
            const double scale = 1.0 + std::fabs(w) + std::fabs(v);
            ASSERT_NEAR(u[i - 1].omega_radps, w, 2e-5 * scale) << "trial " << trial << " joint " << i;
            ASSERT_NEAR(u[i - 1].v_mps, v, 2e-5 * scale) << "trial " << trial << " joint " << i;
        }
        nsnt_twist_t down[NSNT_MAX_TRAILERS + 1];
        nsnt_chain_propagate_sc(&k, sc, u[0], down);
        EXPECT_NEAR(down[n].omega_radps, phi.omega_radps, 1e-4) << "trial " << trial;
        EXPECT_NEAR(down[n].v_mps, phi.v_mps, 1e-4) << "trial " << trial;
    }
}

TEST(Cascade, ExactModelGivesUNEqualPhiThroughRandomChainsUpToTheMaximum)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> beta_d(-1.0f, 1.0f);
    std::uniform_real_distribution<float> phi_d(-1.0f, 1.0f);
    double worst_rel = 0.0;
    double worst_gain = 0.0;
    for (uint16_t n = 1; n <= NSNT_MAX_TRAILERS; ++n) {
        for (int trial = 0; trial < 50; ++trial) {
            const float sign = (trial % 2) ? 1.0f : -1.0f;
            // |Lh| >= 0.5 L keeps prod(L/|Lh|) below 2^20 for N = 20, so a
            // float result stays meaningful (paper-notes: the gain, not CPU,
            // limits N); beyond N = 20 (a build with a larger trailer cap)
            // |Lh| >= 2^(-20/N) L keeps the same bound.
            const float lh_min_ratio = std::max(0.5f, std::exp2(-20.0f / static_cast<float>(n)));
            const nsnt_chain_t c = nsnt_test::random_chain(rng, n, sign, lh_min_ratio, 0.95f);
            float beta[NSNT_MAX_TRAILERS];
            for (uint16_t i = 0; i < n; ++i)
                beta[i] = beta_d(rng);
            const nsnt_twist_t phi{phi_d(rng), phi_d(rng)};
            const nsnt_twist_t uN = closed_inner_loop(c, c, beta, phi);
            const double gain = inverse_product_norm(c, beta);
            const double err = std::hypot(uN.omega_radps - phi.omega_radps, uN.v_mps - phi.v_mps);
            const double rel = err / std::hypot(phi.omega_radps, phi.v_mps);
            worst_rel = std::max(worst_rel, rel);
            worst_gain = std::max(worst_gain, gain);
            // Rounding in the N forward and N backward steps: ~4N float eps,
            // amplified at most by the conditioning of the chain.
            EXPECT_LT(rel, 1e-6 * n * std::max(1.0, std::sqrt(gain)))
                << "N = " << n << " trial " << trial << " gain " << gain;
        }
    }
    std::printf("[ figures ] worst relative |u_N - Phi| = %.3g, largest ||prod J^-1|| = %.3g\n", worst_rel, worst_gain);
}

// Returns H = J_N...J_1 * J^_1^-1...J^_N^-1 - I (eq. 34), column by column
// through the firmware's own cascade and propagation.
Mat2d mismatch_H(const nsnt_chain_t &truth, const nsnt_chain_t &model, const float *beta)
{
    const nsnt_twist_t c1 = closed_inner_loop(truth, model, beta, nsnt_twist_t{1.0f, 0.0f});
    const nsnt_twist_t c2 = closed_inner_loop(truth, model, beta, nsnt_twist_t{0.0f, 1.0f});
    return {c1.omega_radps - 1.0, c2.omega_radps, c1.v_mps, c2.v_mps - 1.0};
}

TEST(Cascade, MismatchMatrixHIsZeroOnlyForAnExactModel)
{
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> beta_d(-1.2f, 1.2f);
    for (int trial = 0; trial < 200; ++trial) {
        const uint16_t n = static_cast<uint16_t>(1 + trial % 8);
        const nsnt_chain_t truth = nsnt_test::random_chain(rng, n, 1.0f, 0.2f, 0.9f);
        float beta[NSNT_MAX_TRAILERS];
        for (uint16_t i = 0; i < n; ++i)
            beta[i] = beta_d(rng);
        EXPECT_LT(nsnt_test::norm2(mismatch_H(truth, truth, beta)), 1e-4) << "exact model, trial " << trial;

        // Perturb one parameter of one trailer by 10% (rho = 1.1, eq. 29).
        nsnt_chain_t model = truth;
        const uint16_t k = static_cast<uint16_t>(trial % n);
        if (trial % 2) {
            model.Lh_m[k] *= 1.1f;
        } else {
            model.L_m[k] *= 1.1f;
        }
        EXPECT_GT(nsnt_test::norm2(mismatch_H(truth, model, beta)), 1e-3)
            << "model off by 10% in trailer " << k + 1 << ", trial " << trial;
    }
}

// Returns the shape rates beta_dot(beta) under perfect output tracking,
// u_N = u_Nr (the zero dynamics, eq. 27), using the firmware kinematics.
std::vector<double> zero_dynamics(const nsnt_chain_t &c, const std::vector<float> &beta, nsnt_twist_t u_Nr)
{
    nsnt_twist_t u[NSNT_MAX_TRAILERS + 1];
    float rates[NSNT_MAX_TRAILERS];
    nsnt_chain_propagate(&c, beta.data(), nsnt_cascade(&c, beta.data(), u_Nr), u);
    nsnt_shape_rates(c.n_trailers, u, rates);
    return std::vector<double>(rates, rates + c.n_trailers);
}

TEST(Cascade, ZeroDynamicsJacobianIsUpperTriangularWithDiagonalVPrevOverLh)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> beta_d(-0.8f, 0.8f);
    for (int trial = 0; trial < 40; ++trial) {
        const uint16_t n = static_cast<uint16_t>(1 + trial % 6);
        const float sign = (trial % 2) ? 1.0f : -1.0f;
        const nsnt_chain_t c = nsnt_test::random_chain(rng, n, sign, 0.3f, 0.9f);
        std::vector<float> beta(n);
        for (auto &b : beta)
            b = beta_d(rng);
        const nsnt_twist_t u_Nr{0.2f, -0.15f * sign};

        // Reference velocities of every segment at this shape (eq. 4).
        std::vector<nsnt_twist_t> u_r(n + 1);
        u_r[n] = u_Nr;
        for (int i = n; i >= 1; --i) {
            u_r[i - 1] = nsnt_J_inv_apply(c.L_m[i - 1], c.Lh_m[i - 1], beta[i - 1], u_r[i]);
        }

        const float h = 2e-3f;
        for (uint16_t j = 0; j < n; ++j) {
            std::vector<float> bp = beta, bm = beta;
            bp[j] += h;
            bm[j] -= h;
            const std::vector<double> fp = zero_dynamics(c, bp, u_Nr);
            const std::vector<double> fm = zero_dynamics(c, bm, u_Nr);
            for (uint16_t i = 0; i < n; ++i) {
                const double dfdb = (fp[i] - fm[i]) / (2.0 * static_cast<double>(h));
                if (i > j) {
                    EXPECT_NEAR(dfdb, 0.0, 1e-3) << "below the diagonal: row " << i + 1 << " col " << j + 1;
                } else if (i == j) {
                    const double a_ii = u_r[i].v_mps / c.Lh_m[i];
                    EXPECT_NEAR(dfdb, a_ii, 2e-3 * std::max(1.0, std::fabs(a_ii)))
                        << "a_" << i + 1 << i + 1 << " (eq. 26), trial " << trial;
                }
            }
        }
    }
}

} // namespace

namespace {

TEST(Cascade, ChainStepsAreTheSegmentVelocitiesOfItsCommand)
{
    // u_out[0] is the command; propagating it down the (exact) model gives
    // back every intermediate step: what the jackknife monitor relies on.
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> beta_d(-1.0f, 1.0f);
    for (int trial = 0; trial < 100; ++trial) {
        const uint16_t n = static_cast<uint16_t>(1 + trial % 10);
        const nsnt_chain_t c = nsnt_test::random_chain(rng, n, (trial % 2) ? 1.0f : -1.0f, 0.4f, 0.9f);
        float beta[NSNT_MAX_TRAILERS];
        for (uint16_t i = 0; i < n; ++i)
            beta[i] = beta_d(rng);
        const nsnt_twist_t phi{0.2f, -0.05f};
        nsnt_twist_t steps[NSNT_MAX_TRAILERS + 1], down[NSNT_MAX_TRAILERS + 1];
        nsnt_cascade_chain(&c, beta, phi, steps);
        const nsnt_twist_t u0 = nsnt_cascade(&c, beta, phi);
        EXPECT_FLOAT_EQ(steps[0].omega_radps, u0.omega_radps);
        EXPECT_FLOAT_EQ(steps[0].v_mps, u0.v_mps);
        nsnt_chain_propagate(&c, beta, steps[0], down);
        for (uint16_t i = 0; i <= n; ++i) {
            const double scale = std::max(1.0, static_cast<double>(std::hypot(steps[i].omega_radps, steps[i].v_mps)));
            EXPECT_NEAR(down[i].omega_radps, steps[i].omega_radps, 1e-4 * scale) << "segment " << i;
            EXPECT_NEAR(down[i].v_mps, steps[i].v_mps, 1e-4 * scale) << "segment " << i;
        }
    }
}

} // namespace
