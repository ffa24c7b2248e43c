#include "bearing_sim/model/statics.hpp"

#include "common/core/error.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace bearing {

namespace {

struct NewtonOutcome {
    bool converged = false;
    int iterations = 0;
    double residual = 0.0;
};

/// Solves K x = b for the static tangent K: Cholesky when K is symmetric (to 1e-12 relative, as the
/// contact forces derive from a potential) and positive definite, as near a stable equilibrium;
/// partial-pivoting LU otherwise.
Eigen::VectorXd solve_tangent(const Eigen::MatrixXd& K, const Eigen::VectorXd& b) {
    if ((K - K.transpose()).lpNorm<Eigen::Infinity>() <= 1e-12 * K.lpNorm<Eigen::Infinity>()) {
        const Eigen::LLT<Eigen::MatrixXd> llt(K);
        if (llt.info() == Eigen::Success) {
            Eigen::VectorXd x = llt.solve(b);
            if (x.allFinite()) return x;
        }
    }
    return K.partialPivLu().solve(b);
}

NewtonOutcome newton(const BearingModel& model, Eigen::VectorXd& x, const Eigen::VectorXd& f_ext,
                     double tol_f, const StaticOptions& o) {
    const int n = model.size();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd f(n), fn(n);
    Eigen::MatrixXd K(n, n);
    NewtonOutcome out;
    model.evaluate(x, zero, {&f, &K, nullptr, nullptr});
    Eigen::VectorXd r = f - f_ext;
    double rnorm = r.lpNorm<Eigen::Infinity>();
    for (int it = 0; it < o.max_newton; ++it) {
        if (!std::isfinite(rnorm)) break;
        const Eigen::VectorXd dx = solve_tangent(K, -r);
        if (!dx.allFinite()) break;
        double step = 1.0;
        bool accepted = false;
        Eigen::VectorXd xn;
        for (int ls = 0; ls < 30; ++ls) {
            xn = x + step * dx;
            model.evaluate(xn, zero, {&fn, nullptr, nullptr, nullptr});
            const double rn = (fn - f_ext).lpNorm<Eigen::Infinity>();
            if (std::isfinite(rn) && (rn < (1.0 - 1e-4 * step) * rnorm || rn <= tol_f)) {
                accepted = true;
                break;
            }
            step *= 0.5;
        }
        if (!accepted) break;
        x = xn;
        out.iterations = it + 1;
        model.evaluate(x, zero, {&f, &K, nullptr, nullptr});
        r = f - f_ext;
        rnorm = r.lpNorm<Eigen::Infinity>();
        const double dxn = step * dx.lpNorm<Eigen::Infinity>();
        if (rnorm <= tol_f || (dxn <= o.step_tolerance && rnorm <= 1e3 * tol_f)) {
            out.converged = true;
            break;
        }
    }
    out.residual = rnorm;
    return out;
}

/// Why a Newton solve failed, for messages.
std::string newton_failure(const NewtonOutcome& nw) {
    return "Newton did not converge (residual " + common::format_value(nw.residual) + " N after " +
           std::to_string(nw.iterations) + " iterations)";
}

/// Continuation in load from the dry rigid-ring start under the first of o.continuation_steps load steps
/// into x. Each step starts from the previous step's equilibrium; a step that fails ends the continuation
/// (continuing from an unconverged state could report an equilibrium that the path never reached) with
/// res.message saying where, after `direct` (why the direct solve failed). Adds the iterations to res.
NewtonOutcome load_continuation(const BearingModel& model, Eigen::VectorXd& x, double tol_f,
                                const StaticOptions& o, const std::string& direct, StaticResult& res) {
    const int steps = o.continuation_steps;
    x = model.initial_guess(1.0 / steps);
    const Eigen::VectorXd f_full = model.external_force();
    NewtonOutcome nw;
    for (int k = 1; k <= steps; ++k) {
        const double lam = static_cast<double>(k) / steps;
        nw = newton(model, x, lam * f_full, tol_f, o);
        res.iterations += nw.iterations;
        if (!nw.converged) {
            res.message = direct + "; load continuation failed at step " + std::to_string(k) + " of " +
                          std::to_string(steps) + " (load fraction " + common::format_value(lam) +
                          ", residual " + common::format_value(nw.residual) + " N after " +
                          std::to_string(nw.iterations) + " iterations)";
            break;
        }
    }
    return nw;
}

/// Equilibrium x: Newton (with the load continuation as fallback) alternating with refreshes of the contact
/// points and laws until the reference contact angles settle; then the residual with the final reference.
/// Fills res.converged, residual, iterations and message (throws common::Error from the model).
void solve_equilibrium(BearingModel& model, Eigen::VectorXd& x, double tol_f, const StaticOptions& o,
                       StaticResult& res) {
    model.set_reference(x);
    bool ok = false;
    for (int pass = 0; pass < o.max_reference_updates; ++pass) {
        Eigen::VectorXd trial = x;
        NewtonOutcome nw = newton(model, trial, model.external_force(), tol_f, o);
        res.iterations += nw.iterations;
        if (!nw.converged && o.continuation_steps >= 1)
            nw = load_continuation(model, trial, tol_f, o, newton_failure(nw), res);
        res.residual = nw.residual;
        if (!nw.converged) {
            if (res.message.empty()) // no continuation (continuation_steps = 0)
                res.message = newton_failure(nw);
            break;
        }
        x = trial;
        const double change = model.set_reference(x);
        if (change <= o.angle_tolerance) {
            ok = true;
            break;
        }
    }
    if (ok) {
        // Residual with the final reference.
        Eigen::VectorXd f(model.size());
        model.evaluate(x, Eigen::VectorXd::Zero(model.size()), {&f, nullptr, nullptr, nullptr});
        res.residual = (f - model.external_force()).lpNorm<Eigen::Infinity>();
        res.converged = res.residual <= 1e3 * tol_f;
        if (!res.converged)
            res.message = "residual " + common::format_value(res.residual) + " N after refresh";
    } else if (res.message.empty()) {
        res.message =
            "contact points did not settle in " + std::to_string(o.max_reference_updates) + " passes";
    }
}

/// Contact states, axial stiffness and displacement, and radial displacement of the state res.x.
void describe_equilibrium(const BearingModel& model, StaticResult& res) {
    const Eigen::VectorXd& x = res.x;
    const int n = model.size();
    Eigen::MatrixXd K(n, n);
    model.evaluate(x, Eigen::VectorXd::Zero(n), {nullptr, &K, nullptr, &res.balls});
    const Eigen::VectorXd& g = model.unit_axial_load();
    res.axial_displacement = g.dot(x);
    const Eigen::VectorXd dx = solve_tangent(K, g);
    res.axial_stiffness = dx.allFinite() && g.dot(dx) > 0 ? 1.0 / g.dot(dx) : 0.0;
    const auto rigid = model.ring().rigid_motions();
    const Eigen::MatrixXd& Mr = model.ring().mass();
    const Eigen::VectorXd cx = rigid.col(0);
    res.radial_displacement = cx.dot(Mr * x.head(model.ring_size())) / cx.dot(Mr * cx);
}

} // namespace

StaticResult solve_static(BearingModel& model, const Eigen::VectorXd* start, const StaticOptions& o) {
    StaticResult res;
    const BearingConfig& cfg = model.config();
    const double load_scale = cfg.operating.axial_load + cfg.operating.radial_load;
    const double tol_f = o.force_tolerance * load_scale;
    Eigen::VectorXd x = start ? *start : model.initial_guess();
    try {
        solve_equilibrium(model, x, tol_f, o, res);
    } catch (const common::Error& e) {
        res.converged = false;
        res.message = e.what();
    }
    res.x = x;
    describe_equilibrium(model, res);
    return res;
}

} // namespace bearing
