#include "bearing_sim/transient/transient_analysis.hpp"

#include "common/core/error.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

namespace bearing {

namespace {
constexpr double deg = std::numbers::pi / 180.0;
} // namespace

BearingDynamics::BearingDynamics(BearingModel& model, Eigen::VectorXd force_vector,
                                 const SampledSignal* signal)
    : model_(model), f_static_(model.external_force()), b_(std::move(force_vector)), signal_(signal) {
    if (signal_ && b_.size() != model_.size())
        throw common::Error("bearing dynamics: force vector has " + std::to_string(b_.size()) +
                            " entries, the model " + std::to_string(model_.size()));
}

void BearingDynamics::external_force(double t, Eigen::VectorXd& f) {
    if (signal_)
        f = f_static_ + signal_->at(t) * b_;
    else
        f = f_static_;
}

void BearingDynamics::tangent(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::MatrixXd& K,
                              Eigen::MatrixXd& C) {
    model_.evaluate(x, v, {nullptr, &K, &C, nullptr});
}

double bearing_energy_change(const BearingModel& model, const Eigen::VectorXd& x, const Eigen::VectorXd& v,
                             const Eigen::VectorXd& x_ref, const Eigen::VectorXd& f_static) {
    if (model.config().contact.model != ContactModel::dry && model.speed_rpm() != 0.0)
        throw common::Error(
            "bearing energy: needs dry Hertz contacts (contact.model = dry or shaft speed 0), got " +
            to_string(model.config().contact.model) + " at " + common::format_value(model.speed_rpm()) +
            " rpm");
    const int nr = model.ring_size();
    std::vector<BallEval> ref;
    model.evaluate(x_ref, Eigen::VectorXd::Zero(model.size()), {nullptr, nullptr, nullptr, &ref});
    Eigen::VectorXd di, dout, di0, do0;
    model.contact_approaches(x, di, dout);
    model.contact_approaches(x_ref, di0, do0);
    const Eigen::VectorXd dx = x - x_ref;
    const Eigen::VectorXd dq = dx.head(nr);
    double e = 0.5 * v.dot(model.mass() * v) +
               0.5 * dq.dot(model.ring().stiffness() * (x.head(nr) + x_ref.head(nr))) - f_static.dot(dx);
    auto hertz = [](const ContactEval& c, double d0, double d) {
        if (!(c.approach > 0.0 && d > 0.0 && d0 > 0.0))
            throw common::Error("bearing energy: a contact is open (approach " + common::format_value(d) +
                                " m)");
        const double k = c.force / std::pow(c.approach, 1.5);
        return 0.4 * k * std::pow(d0, 2.5) * std::expm1(2.5 * std::log1p((d - d0) / d0));
    };
    for (int s = 0; s < model.balls(); ++s) {
        e += hertz(ref[static_cast<std::size_t>(s)].inner, di0(s), di(s));
        e += hertz(ref[static_cast<std::size_t>(s)].outer, do0(s), dout(s));
    }
    return e;
}

NewmarkOptions newmark_options(const TransientSettings& t) {
    NewmarkOptions o;
    o.dt = 1.0 / (t.sample_rate_hz * t.substeps);
    // The residual is judged against the dynamic excitation, not the static preload (which would make a
    // small-amplitude analysis drown in solver noise): |r| <= residual_tolerance x RMS of the random force.
    o.residual_tolerance = 0.0;
    o.residual_absolute = t.residual_tolerance * t.amplitude_n;
    o.increment_tolerance = t.increment_tolerance;
    o.max_iterations = t.max_iterations;
    o.refresh_ratio = t.refresh_ratio;
    return o;
}

namespace {

/// Generalised force vector b of a unit excitation at the configured site (ball or ring) and direction.
Eigen::VectorXd excitation_vector(const BearingModel& model, const TransientSettings& ts) {
    return ts.site == ExcitationSite::ball
               ? ball_force_vector(model, ts.ball - 1, ts.direction_deg * deg)
               : ring_force_vector(model, ts.ring_angle_deg * deg, ts.direction_deg * deg);
}

/// Throws common::Error when transient.store would keep more than 4 GB of time series for N samples of n
/// coordinates and m modes.
void check_store_memory(const BearingConfig& cfg, int n, int m, std::size_t N) {
    const TransientSettings& ts = cfg.transient;
    const double per_sample = ts.store == TransientStore::all     ? n + 2.0 * m
                              : ts.store == TransientStore::modal ? 2.0 * m
                                                                  : 0.0;
    const double bytes = 8.0 * per_sample * static_cast<double>(N);
    if (bytes > 4e9)
        throw common::Error(cfg.raw.where("transient.store") +
                            ": transient.store = " + cfg.raw.string("transient.store") + " would keep " +
                            common::format_value(std::round(bytes / 1e8) / 10) +
                            " GB of time series in memory (limit 4 GB): use modal or none for long runs");
}

/// Welch settings of the [transient] section.
WelchOptions welch_options(const TransientSettings& ts) {
    WelchOptions wopt;
    wopt.sample_rate_hz = ts.sample_rate_hz;
    wopt.segment = ts.segment;
    wopt.overlap = ts.overlap;
    wopt.window = ts.window == WelchWindow::hann ? SpectralWindow::hann : SpectralWindow::rectangular;
    return wopt;
}

/// Integrates R.samples output samples from the static state xs (integrator initialised there) and records
/// them into R: the stored time series, the drive-point velocity, the largest ball excursion and approach
/// change, and the Welch channels (modal velocities eta_dot = PhiT_M v, then the drive point) after the
/// discarded start; the wall time and the Newmark statistics.
void integrate_and_record(const BearingModel& model, NewmarkIntegrator& integrator, const Eigen::VectorXd& xs,
                          const Eigen::MatrixXd& PhiT_M, const TransientSettings& ts, WelchEstimator& welch,
                          BearingTransientResult& R, const std::function<void(double)>& progress) {
    const int n = model.size();
    const auto m = static_cast<int>(PhiT_M.rows());
    const auto N = static_cast<std::size_t>(R.samples);
    if (ts.store == TransientStore::all) R.x.reserve(N * static_cast<std::size_t>(n));
    if (ts.store != TransientStore::none) {
        R.eta.reserve(N * static_cast<std::size_t>(m));
        R.eta_dot.reserve(N * static_cast<std::size_t>(m));
    }
    R.drive_velocity.reserve(N);
    Eigen::VectorXd eta(m), eta_dot(m), channels(m + 1), dx(n);
    Eigen::VectorXd di0, do0, di, dout;
    model.contact_approaches(xs, di0, do0);
    const int nr = model.ring_size();
    const long long report_every = std::max<long long>(1, R.samples / 100);
    const auto t0 = std::chrono::steady_clock::now();
    for (long long i = 0; i < R.samples; ++i) {
        if (i > 0) integrator.advance(ts.substeps);
        const NewmarkState& s = integrator.state();
        dx = s.x - xs;
        eta.noalias() = PhiT_M * dx;
        eta_dot.noalias() = PhiT_M * s.v;
        const double drive = R.force_vector.dot(s.v);
        R.max_ball_excursion = std::max(R.max_ball_excursion, dx.tail(n - nr).lpNorm<Eigen::Infinity>());
        model.contact_approaches(s.x, di, dout);
        R.max_approach_change =
            std::max({R.max_approach_change, ((di - di0).array() / di0.array()).abs().maxCoeff(),
                      ((dout - do0).array() / do0.array()).abs().maxCoeff()});
        R.drive_velocity.push_back(drive);
        if (ts.store == TransientStore::all) R.x.insert(R.x.end(), s.x.data(), s.x.data() + n);
        if (ts.store != TransientStore::none) {
            R.eta.insert(R.eta.end(), eta.data(), eta.data() + m);
            R.eta_dot.insert(R.eta_dot.end(), eta_dot.data(), eta_dot.data() + m);
        }
        if (i >= R.discarded) {
            channels.head(m) = eta_dot;
            channels(m) = drive;
            welch.push(R.force[static_cast<std::size_t>(i)], channels.data());
        }
        if (progress && (i + 1) % report_every == 0) progress(static_cast<double>(i + 1) / R.samples);
    }
    R.integration_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    R.newmark = integrator.stats();
}

/// R.modes from the undamped modes, their participations p, the damping matrix C, the complex modes and
/// their matches, and the mobilities of R.frf: per mode the projection and complex-eigenvalue damping and,
/// for excited modes, the frequency-domain estimates.
void damp_modes(const std::vector<BearingMode>& modes, const Eigen::VectorXd& p, const Eigen::MatrixXd& C,
                const std::vector<ComplexMode>& complex, const std::vector<ModeMatch>& match,
                const TransientSettings& ts, BearingTransientResult& R) {
    const int m = static_cast<int>(modes.size());
    const double p_max = p.cwiseAbs().maxCoeff();
    const Eigen::MatrixXcd H = R.frf.h1();
    const Eigen::MatrixXd coh = R.frf.coherence();
    FrfDampingOptions dopt;
    dopt.search_width = ts.search_width;
    dopt.band_min_hz = ts.band_min_hz;
    dopt.band_max_hz = ts.band_max_hz;
    for (int k = 0; k < m; ++k) {
        TransientModeDamping d;
        d.mode = modes[static_cast<std::size_t>(k)];
        d.participation = p(k);
        d.excited = std::fabs(p(k)) > 1e-6 * p_max;
        d.zeta_projection = projected_zeta(C, d.mode);
        const ModeMatch& mm = match[static_cast<std::size_t>(k)];
        if (mm.index >= 0) {
            d.zeta_eigen = complex[static_cast<std::size_t>(mm.index)].zeta;
            d.f_eigen_hz = complex[static_cast<std::size_t>(mm.index)].f_hz;
            d.eigen_correlation = mm.correlation;
        }
        if (d.excited) {
            const Eigen::VectorXcd Y = H.col(k) / p(k);
            d.frf = estimate_frf_damping(R.frf.frequency_hz, Y, coh.col(k), d.mode.f_hz, dopt);
        } else {
            d.frf.note = "not excited: zero participation of the force in this mode";
        }
        R.modes.push_back(std::move(d));
    }
}

} // namespace

BearingTransientResult run_bearing_transient(const BearingConfig& cfg,
                                             const std::shared_ptr<const OuterRing>& ring,
                                             const std::function<void(double)>& progress) {
    const TransientSettings& ts = cfg.transient;
    BearingTransientResult R;
    BearingModel model(cfg, ring);
    model.set_time(0.0);
    R.statics = run_static(model);
    const Eigen::VectorXd xs = R.statics.x;
    const int n = model.size();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);

    // Modes and the force vector.
    std::vector<BearingMode> modes = solve_modes(model, xs, cfg.analysis.max_frequency_hz);
    if (modes.empty())
        throw common::Error("transient: no mode below analysis.max_frequency = " +
                            common::format_value(cfg.analysis.max_frequency_hz) + " Hz");
    R.force_vector = excitation_vector(model, ts);
    const Eigen::VectorXd p = align_degenerate_modes(modes, R.force_vector);
    const int m = static_cast<int>(modes.size());

    // Linearised damped system at the static state.
    Eigen::MatrixXd K(n, n), C(n, n);
    model.evaluate(xs, zero, {nullptr, &K, &C, nullptr});
    const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
    const std::vector<ComplexMode> complex = complex_modes(model.mass(), C, Ks);
    R.mass = model.mass();
    R.stiffness = Ks;
    R.damping = C;
    const std::vector<ModeMatch> match = match_complex_modes(model.mass(), modes, complex);

    // Excitation.
    R.sample_rate_hz = ts.sample_rate_hz;
    R.samples = std::llround(ts.duration_s * ts.sample_rate_hz);
    R.discarded = std::llround(ts.discard_s * ts.sample_rate_hz);
    R.force = band_limited_random(
        {ts.sample_rate_hz, R.samples, ts.band_min_hz, ts.band_max_hz, ts.amplitude_n, ts.seed});
    const SampledSignal signal(R.force, ts.sample_rate_hz);

    // Integration.
    if (ts.contact_interpolation) model.enable_contact_interpolation(xs);
    R.interpolated_contacts = model.interpolated_contacts();
    R.max_force_error = model.interpolation_force_error();
    BearingDynamics system(model, R.force_vector, &signal);
    const NewmarkOptions nopt = newmark_options(ts);
    R.dt = nopt.dt;
    NewmarkIntegrator integrator(system, nopt);
    integrator.initialize(0.0, xs, zero);
    Eigen::MatrixXd PhiT_M(m, n);
    for (int k = 0; k < m; ++k)
        PhiT_M.row(k) = (model.mass() * modes[static_cast<std::size_t>(k)].shape).transpose();
    WelchEstimator welch(m + 1, welch_options(ts));
    check_store_memory(cfg, n, m, static_cast<std::size_t>(R.samples));
    integrate_and_record(model, integrator, xs, PhiT_M, ts, welch, R, progress);

    // Transfer functions and damping.
    R.frf = welch.estimate();
    damp_modes(modes, p, C, complex, match, ts, R);
    return R;
}

} // namespace bearing
