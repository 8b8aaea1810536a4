#include "identification.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multilarge_nlinear.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "format.h"
#include "units.h"

namespace hil::ident {

namespace {

constexpr ChannelInfo kChannels[] = {
    {Channel::Theta, "theta_deg", "theta", "deg", kDegPerRad},
    {Channel::ThetaDot, "theta_dot_rad_s", "theta_dot", "rad/s", 1.0},
    {Channel::P1, "p1_Pa", "p1", "Pa", 1.0},
    {Channel::P2, "p2_Pa", "p2", "Pa", 1.0},
    {Channel::PL, "p_L_Pa", "p_L", "Pa", 1.0},
    {Channel::Xv, "x_v_m", "x_v", "m", 1.0},
};

std::size_t index(Channel c) { return static_cast<std::size_t>(c); }

double channel_value(const Measurement& m, Channel c) {
    switch (c) {
        case Channel::Theta:
            return m.theta_rad;
        case Channel::ThetaDot:
            return m.theta_dot_rad_s;
        case Channel::P1:
            return m.p1_pa;
        case Channel::P2:
            return m.p2_pa;
        case Channel::PL:
            return m.p_L_pa;
        case Channel::Xv:
            return m.x_v_m;
    }
    return 0.0;
}

// The valve's states depend only on u and these (docs/model.md §2.4): other parameters leave
// the valve's trajectory as it is.
bool moves_valve(const ParameterInfo* p) {
    return p && (p->key == "k_v" || p->key == "omega_v" || p->key == "zeta_v");
}

// In log space a parameter whose range starts at 0 can only approach it: below 1e-9 of its
// range's top it has no effect the data could show, and the fit says so rather than drift.
double fit_minimum(const ParameterInfo& info) {
    return info.min > 0.0 ? info.min : 1e-9 * info.max;
}

constexpr double kBadResidual = 1e6;  // a failed simulation's residuals: refused
// A rail: at least kRailSamples readings equal the extreme, and kRailPileUp times more than
// the nearest value inside it (plus one) has. A quantized card repeats its extreme reading by
// chance (three times in one of the 6 s test recordings, which then lost 2385 samples of p1);
// a sensor driven past its range piles its readings up there (x_v: 917 of 6000).
constexpr std::ptrdiff_t kRailSamples = 3, kRailPileUp = 3;
// The trust region's convergence: a step below 1e-6 of every unknown, or a gradient below
// 1e-10 of the cost. It only has to bring the fit near the minimum; Gauss-Newton finishes it
// (gauss_newton), where the trust region's last steps crawled.
constexpr double kXtol = 1e-6, kGtol = 1e-10;
constexpr int kPolishRounds = 4;  // joint solves, with the states solved alone between them
constexpr int kNewtonSteps = 20;  // at most, after the joint solves (gauss_newton)
constexpr std::size_t kWarmUpSegments = 24;  // a long recording's warm-up fit (fit)
constexpr double kLogStep = 1e-5;            // finite-difference step in ln(parameter)
// Trials in a row refused for leaving a parameter's range before the fit stops: the data
// push the parameter out of what the model allows.
constexpr int kMaxRefused = 8;
// The free states' units in the joint vector (rad, rad/s, Pa, Pa: each about one when it
// moves by what the data resolve) and their finite-difference steps.
constexpr double kStateScale[] = {1e-3, 1e-2, 1e4, 1e4};
constexpr double kStateStep[] = {1e-7, 1e-6, 1.0, 1.0};

// The fixed part of a fit: the data, the channels and their weights, the segments.
class Problem {
  public:
    Problem(const Data& data, const std::vector<Unknown>& unknowns, const Options& options)
        : data_(data), unknowns_(unknowns), options_(options) {
        const bool two = options.plant_kind == PlantKind::TwoChamber;
        local_ = two ? 4 : 3;
        valve_ = two ? 4 : 3;
        for (Channel c : all_channels()) {
            if (!data.has(c) || !plant_has_channel(c)) continue;
            // p_L with both chambers measured is p1 − α p2 again: counted once.
            if (c == Channel::PL && two && data.has(Channel::P1) && data.has(Channel::P2)) continue;
            used_.push_back(c);
            double s = options.sigma[index(c)];
            if (!std::isfinite(s)) s = noise_sigma(data.of(c));
            if (!(s > 0.0)) s = 1e-12 * (1.0 + max_abs(data.of(c)));
            sigma_[index(c)] = s;
            kept_[index(c)] = off_the_rails(data.of(c));
            for (char k : kept_[index(c)]) masked_ += k ? 0 : 1;
        }
        if (!data.has(Channel::Theta))
            throw std::invalid_argument("the recording has no theta_deg: a fit needs θ at least");
        const auto per = static_cast<std::size_t>(std::llround(options.segment_s / data.dt_s));
        if (per < 2 || data.rows() < per)
            throw std::invalid_argument(
                format("the recording has %zu rows of %s s: too short for one segment of %s s "
                       "(%zu rows)",
                       data.rows(), shortest(data.dt_s).c_str(),
                       shortest(options.segment_s).c_str(), per));
        for (std::size_t b = 0; b + per <= data.rows(); b += per) segments_.push_back({b, b + per});
        segments_.back().end = data.rows();  // the remainder joins the last segment
        for (const Segment& s : segments_) residuals_ += (s.end - s.begin) * used_.size();
    }

    std::size_t size() const { return residuals_; }
    // Residual entries left out: samples at a sensor's rail (unclipped below).
    std::size_t masked() const { return masked_; }
    const std::vector<char>& kept(Channel c) const { return kept_[index(c)]; }
    std::size_t segments() const { return segments_.size(); }
    std::size_t local() const { return local_; }
    std::size_t unknowns() const { return unknowns_.size(); }
    const std::vector<Channel>& used() const { return used_; }
    double sigma(Channel c) const { return sigma_[index(c)]; }

    // The unknowns' working coordinates: ln(value) for a parameter, offset/σ for an offset.
    double to_z(std::size_t j, double value) const {
        const Unknown& u = unknowns_[j];
        return u.parameter ? std::log(value) : value / sigma_[index(u.channel)];
    }
    double from_z(std::size_t j, double z) const {
        const Unknown& u = unknowns_[j];
        return u.parameter ? std::exp(z) : z * sigma_[index(u.channel)];
    }

    struct Point {
        PlantParameters parameters;
        std::array<double, kChannelCount> offsets{};
    };
    Point point(const double* z) const {
        Point p{options_.base, {}};
        for (std::size_t j = 0; j < unknowns_.size(); ++j) {
            const Unknown& u = unknowns_[j];
            if (u.parameter) {
                p.parameters.*u.parameter->member = from_z(j, z[j]);
            } else {
                p.offsets[index(u.channel)] = from_z(j, z[j]);
            }
        }
        return p;
    }

    // The valve's states at each row, simulated from u from rest (or the measured x_v) with
    // the mechanical states held where they start (the valve does not feel them).
    std::vector<std::array<double, 2>> valve_rows(const PlantParameters& parameters) const {
        auto plant = make_plant(options_.plant_kind, parameters);
        auto integrator = make_integrator(options_.integrator, plant->dimension());
        const PlantState rest = plant->initial_state();
        PlantState x = rest;
        x[valve_] = data_.has(Channel::Xv) ? data_.of(Channel::Xv)[0] : 0.0;
        x[valve_ + 1] = 0.0;
        std::vector<std::array<double, 2>> rows(data_.rows());
        for (std::size_t k = 0; k < data_.rows(); ++k) {
            rows[k] = {x[valve_], x[valve_ + 1]};
            for (std::size_t i = 0; i < valve_; ++i)
                x[static_cast<int>(i)] = rest[static_cast<int>(i)];
            integrator->advance(*plant, x, data_.u_a[k], data_.dt_s);
        }
        return rows;
    }

    // A first guess of a segment's free initial states from the measurements at its start.
    Eigen::VectorXd first_guess(std::size_t s, const PlantParameters& parameters) const {
        const std::size_t b = segments_[s].begin;
        const auto& theta = data_.of(Channel::Theta);
        Eigen::VectorXd x(static_cast<Eigen::Index>(local_));
        x[0] = theta[b];
        if (data_.has(Channel::ThetaDot)) {
            x[1] = data_.of(Channel::ThetaDot)[b];
        } else {  // a central difference over ±2 rows, one-sided at the ends
            const std::size_t lo = b >= 2 ? b - 2 : 0, hi = std::min(b + 2, data_.rows() - 1);
            x[1] = (theta[hi] - theta[lo]) / (static_cast<double>(hi - lo) * data_.dt_s);
        }
        const DerivedParameters d = derive(parameters);
        const double a = d.alpha, a3 = a * a * a;
        double p_L = d.p_L0;
        if (data_.has(Channel::PL)) p_L = data_.of(Channel::PL)[b];
        if (local_ == 4) {
            if (data_.has(Channel::P1) && data_.has(Channel::P2)) {
                x[2] = data_.of(Channel::P1)[b];
                x[3] = data_.of(Channel::P2)[b];
            } else {  // docs/model.md §3.5's split of p_L between the chambers
                x[2] = (p_L + a3 * parameters.p_s) / (1.0 + a3);
                x[3] = a * a * (parameters.p_s - p_L) / (1.0 + a3);
            }
        } else {
            x[2] = p_L;
        }
        return x;
    }

    // Simulates segment s from its free states x0 and the valve's rows; writes the weighted
    // residuals (row-major: row, then used channel) and, if asked, the model's values.
    bool simulate(const PlantModel& plant, Integrator& integrator, std::size_t s,
                  const Eigen::VectorXd& x0, const std::vector<std::array<double, 2>>& valve,
                  const std::array<double, kChannelCount>& offsets, double* residual,
                  std::array<std::vector<double>, kChannelCount>* simulated = nullptr) const {
        const Segment& seg = segments_[s];
        PlantState x = PlantState::Zero();
        for (std::size_t i = 0; i < local_; ++i)
            x[static_cast<int>(i)] = x0[static_cast<Eigen::Index>(i)];
        x[valve_] = valve[seg.begin][0];
        x[valve_ + 1] = valve[seg.begin][1];
        bool finite = true;
        double* r = residual;
        for (std::size_t k = seg.begin; k < seg.end; ++k) {
            const Measurement m = plant.measure(x);
            for (Channel c : used_) {
                const double model = channel_value(m, c) + offsets[index(c)];
                const double value = (model - data_.of(c)[k]) / sigma_[index(c)];
                *r++ = !kept_[index(c)][k]              ? 0.0
                       : finite && std::isfinite(value) ? value
                                                        : kBadResidual;
                if (simulated) (*simulated)[index(c)][k] = model;
            }
            if (k + 1 < seg.end && finite) {
                integrator.advance(plant, x, data_.u_a[k], data_.dt_s);
                finite = !integrator.failed() && x.allFinite();
            }
        }
        return finite;
    }

    std::size_t offset_of(std::size_t s) const { return segments_[s].begin * used_.size(); }
    std::size_t rows_of(std::size_t s) const {
        return (segments_[s].end - segments_[s].begin) * used_.size();
    }

    // Every unknown of the joint problem: the P globals (z), then each segment's L free states.
    std::size_t total() const { return unknowns_.size() + segments_.size() * local_; }
    Eigen::VectorXd states_of(const double* v, std::size_t s) const {
        Eigen::VectorXd x(static_cast<Eigen::Index>(local_));
        for (std::size_t i = 0; i < local_; ++i)
            x[static_cast<Eigen::Index>(i)] = v[unknowns_.size() + s * local_ + i] * kStateScale[i];
        return x;
    }
    // The free states' first guess, in the joint vector's scaled units.
    void start_states(const PlantParameters& parameters, double* v) const {
        for (std::size_t s = 0; s < segments_.size(); ++s) {
            const Eigen::VectorXd x = first_guess(s, parameters);
            for (std::size_t i = 0; i < local_; ++i)
                v[unknowns_.size() + s * local_ + i] =
                    x[static_cast<Eigen::Index>(i)] / kStateScale[i];
        }
    }

    // The weighted residuals at v (globals and free states), segment by segment in parallel.
    void residuals(const double* v, double* f, int& simulations,
                   std::array<std::vector<double>, kChannelCount>* simulated = nullptr) const {
        const Point p = point(v);
        const auto valve = valve_rows(p.parameters);
        run(segments_.size(), [&](std::size_t s) {
            auto plant = make_plant(options_.plant_kind, p.parameters);
            auto integrator = make_integrator(options_.integrator, plant->dimension());
            simulate(*plant, *integrator, s, states_of(v, s), valve, p.offsets, f + offset_of(s),
                     simulated);
        });
        simulations += static_cast<int>(segments_.size());
    }

    // Each segment's block of the Jacobian at v (rows_of(s) × (P + L), column-major) by
    // central differences (forward ones were too coarse for the last steps: the fit stalled short
    // of the minimum): a global's column from two simulations with it moved either way (an
    // offset's is exact), a free state's likewise.
    void jacobian(const double* v, std::vector<Eigen::MatrixXd>& blocks, int& simulations) const {
        const std::size_t P = unknowns_.size();
        const Point base = point(v);
        std::vector<std::vector<std::array<double, 2>>> valves(P + 1);
        std::vector<Point> points(P, base);
        valves[P] = valve_rows(base.parameters);
        std::vector<Point> backs(P, base);
        std::vector<std::vector<std::array<double, 2>>> back_valves(P);
        for (std::size_t j = 0; j < P; ++j) {
            std::vector<double> vj(v, v + P);
            if (unknowns_[j].parameter) vj[j] += kLogStep;
            points[j] = point(vj.data());
            if (unknowns_[j].parameter) vj[j] -= 2.0 * kLogStep;
            backs[j] = point(vj.data());
        }
        run(P, [&](std::size_t j) {
            if (!moves_valve(unknowns_[j].parameter)) return;
            valves[j] = valve_rows(points[j].parameters);
            back_valves[j] = valve_rows(backs[j].parameters);
        });
        blocks.resize(segments_.size());
        run(segments_.size(), [&](std::size_t s) {
            const auto n = static_cast<Eigen::Index>(rows_of(s));
            Eigen::MatrixXd& B = blocks[s];
            B.resize(n, static_cast<Eigen::Index>(P + local_));
            const Eigen::VectorXd x = states_of(v, s);
            Eigen::VectorXd r(n), r_back(n);
            for (std::size_t j = 0; j < P; ++j) {
                const auto col = static_cast<Eigen::Index>(j);
                const Unknown& u = unknowns_[j];
                if (!u.parameter) {  // an offset in units of its σ: 1 on its channel's entries
                    B.col(col).setZero();
                    const auto c = static_cast<Eigen::Index>(
                        std::find(used_.begin(), used_.end(), u.channel) - used_.begin());
                    for (Eigen::Index k = c; k < n; k += static_cast<Eigen::Index>(used_.size()))
                        B(k, col) = 1.0;
                    continue;
                }
                auto plant = make_plant(options_.plant_kind, points[j].parameters);
                auto integrator = make_integrator(options_.integrator, plant->dimension());
                simulate(*plant, *integrator, s, x, valves[j].empty() ? valves[P] : valves[j],
                         base.offsets, r.data());
                auto back_plant = make_plant(options_.plant_kind, backs[j].parameters);
                simulate(*back_plant, *integrator, s, x,
                         back_valves[j].empty() ? valves[P] : back_valves[j], base.offsets,
                         r_back.data());
                B.col(col) = (r - r_back) / (2.0 * kLogStep);
            }
            auto plant = make_plant(options_.plant_kind, base.parameters);
            auto integrator = make_integrator(options_.integrator, plant->dimension());
            for (std::size_t i = 0; i < local_; ++i) {
                Eigen::VectorXd xi = x;
                const double h = kStateStep[i];
                xi[static_cast<Eigen::Index>(i)] += h;
                simulate(*plant, *integrator, s, xi, valves[P], base.offsets, r.data());
                xi[static_cast<Eigen::Index>(i)] -= 2.0 * h;
                simulate(*plant, *integrator, s, xi, valves[P], base.offsets, r_back.data());
                // Per unit of the scaled state (the joint vector holds x / kStateScale).
                B.col(static_cast<Eigen::Index>(P + i)) = (r - r_back) / (2.0 * h) * kStateScale[i];
            }
        });
        std::size_t moved = 0;
        for (const Unknown& u : unknowns_) moved += u.parameter ? 1 : 0;
        simulations += static_cast<int>(2 * segments_.size() * (moved + local_));
    }

    void run(std::size_t count, const std::function<void(std::size_t)>& work) const {
        if (options_.parallel) {
            options_.parallel(count, work);
        } else {
            for (std::size_t k = 0; k < count; ++k) work(k);
        }
    }

  private:
    struct Segment {
        std::size_t begin, end;  // rows [begin, end)
    };
    bool plant_has_channel(Channel c) const {
        if (options_.plant_kind == PlantKind::Reduced) return c != Channel::P1 && c != Channel::P2;
        return true;
    }
    static double max_abs(const std::vector<double>& v) {
        double m = 0.0;
        for (double x : v) m = std::max(m, std::abs(x));
        return m;
    }

    const Data& data_;
    const std::vector<Unknown>& unknowns_;
    const Options& options_;
    std::size_t local_ = 4, valve_ = 4;
    std::vector<Channel> used_;
    std::array<double, kChannelCount> sigma_{};
    std::array<std::vector<char>, kChannelCount> kept_;
    std::size_t masked_ = 0;
    std::vector<Segment> segments_;
    std::size_t residuals_ = 0;
};

// What GSL's callbacks share: the problem, and the Jacobian's blocks at the point they were
// taken (GSL asks for products with J several times per iteration).
struct Context {
    const Problem* problem;
    const std::vector<Unknown>* unknowns;
    std::vector<Eigen::MatrixXd> blocks;
    std::vector<double> blocks_at;  // the point of `blocks`
    int evaluations = 0, jacobians = 0, simulations = 0;
    std::string out_of_range;  // the last trial outside a parameter's range, in words
    int refused_in_a_row = 0;  // trials refused for leaving a range since the last good one
};

bool in_range(Context& c, const double* z) {
    const Problem& p = *c.problem;
    for (std::size_t j = 0; j < c.unknowns->size(); ++j) {
        const Unknown& u = (*c.unknowns)[j];
        if (!u.parameter) continue;
        const double value = p.from_z(j, z[j]);
        if (value < fit_minimum(*u.parameter) || value > u.parameter->max) {
            const std::string unit =
                u.parameter->unit == "-" ? "" : " " + std::string(u.parameter->unit);
            c.out_of_range = format(
                "%s left its range during the fit: %s%s is outside "
                "[%s, %s]%s (fix it in the base config or drop it from "
                "--params)",
                std::string(u.parameter->key).c_str(), shortest(value).c_str(), unit.c_str(),
                shortest(fit_minimum(*u.parameter)).c_str(), shortest(u.parameter->max).c_str(),
                unit.c_str());
            return false;
        }
    }
    const std::vector<ParameterProblem> problems = validate(p.point(z).parameters);
    if (!problems.empty()) {
        c.out_of_range = "the fit reached parameters the model refuses: " + problems[0].message;
        return false;
    }
    return true;
}

int gsl_f(const gsl_vector* v, void* data, gsl_vector* f) {
    auto& c = *static_cast<Context*>(data);
    ++c.evaluations;
    // A trial step outside a parameter's range is refused (a cost no step can have), so the
    // trust region shrinks; the fit stops as out_of_range if it keeps pressing there.
    if (!in_range(c, v->data)) {
        gsl_vector_set_all(f, kBadResidual);
        ++c.refused_in_a_row;
        return GSL_SUCCESS;
    }
    c.refused_in_a_row = 0;
    c.problem->residuals(v->data, f->data, c.simulations);
    return GSL_SUCCESS;
}

// J u, Jᵀ u and JᵀJ from the blocks: segment s's rows touch the globals and its own states.
int gsl_df(CBLAS_TRANSPOSE_t trans, const gsl_vector* v, const gsl_vector* u, void* data,
           gsl_vector* out, gsl_matrix* JTJ) {
    auto& c = *static_cast<Context*>(data);
    const Problem& p = *c.problem;
    const std::size_t P = p.unknowns(), L = p.local();
    if (!std::equal(c.blocks_at.begin(), c.blocks_at.end(), v->data) || c.blocks.empty()) {
        if (!in_range(c, v->data)) return GSL_EDOM;
        p.jacobian(v->data, c.blocks, c.simulations);
        c.blocks_at.assign(v->data, v->data + v->size);
        ++c.jacobians;
    }
    const auto G = static_cast<Eigen::Index>(P), Ls = static_cast<Eigen::Index>(L);
    if (u && out) {
        if (trans == CblasNoTrans) {  // out (M) = J u
            const Eigen::Map<const Eigen::VectorXd> ug(u->data, G);
            for (std::size_t s = 0; s < p.segments(); ++s) {
                const Eigen::MatrixXd& B = c.blocks[s];
                const Eigen::Map<const Eigen::VectorXd> us(u->data + P + s * L, Ls);
                Eigen::Map<Eigen::VectorXd> o(out->data + p.offset_of(s), B.rows());
                o = B.leftCols(G) * ug + B.rightCols(Ls) * us;
            }
        } else {  // out (P + S·L) = Jᵀ u
            Eigen::Map<Eigen::VectorXd> og(out->data, G);
            og.setZero();
            for (std::size_t s = 0; s < p.segments(); ++s) {
                const Eigen::MatrixXd& B = c.blocks[s];
                const Eigen::Map<const Eigen::VectorXd> us(u->data + p.offset_of(s), B.rows());
                og += B.leftCols(G).transpose() * us;
                Eigen::Map<Eigen::VectorXd>(out->data + P + s * L, Ls) =
                    B.rightCols(Ls).transpose() * us;
            }
        }
    }
    if (JTJ) {
        gsl_matrix_set_zero(JTJ);
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> A(
            JTJ->data, static_cast<Eigen::Index>(JTJ->size1),
            static_cast<Eigen::Index>(JTJ->size2));
        for (std::size_t s = 0; s < p.segments(); ++s) {
            const Eigen::MatrixXd& B = c.blocks[s];
            const auto at = static_cast<Eigen::Index>(P + s * L);
            A.topLeftCorner(G, G) += B.leftCols(G).transpose() * B.leftCols(G);
            const Eigen::MatrixXd cross = B.rightCols(Ls).transpose() * B.leftCols(G);
            A.block(at, 0, Ls, G) = cross;
            A.block(0, at, G, Ls) = cross.transpose();
            A.block(at, at, Ls, Ls) = B.rightCols(Ls).transpose() * B.rightCols(Ls);
        }
    }
    return GSL_SUCCESS;
}

ChannelFit channel_fit(Channel c, double sigma, const std::vector<double>& all_measured,
                       const std::vector<double>& all_simulated, const std::vector<char>& kept) {
    ChannelFit fit{c, sigma, 0.0, 0.0};
    std::vector<double> measured, simulated;  // the samples the fit used
    for (std::size_t k = 0; k < all_measured.size(); ++k) {
        if (!kept[k]) continue;
        measured.push_back(all_measured[k]);
        simulated.push_back(all_simulated[k]);
    }
    fit.clipped = all_measured.size() - measured.size();
    fit.samples = measured.size();
    const std::size_t n = measured.size();
    if (n == 0) return fit;
    double mean = 0.0;
    for (double y : measured) mean += y;
    mean /= static_cast<double>(n);
    double err = 0.0, spread = 0.0;
    std::vector<double> e(n);
    for (std::size_t k = 0; k < n; ++k) {
        e[k] = measured[k] - simulated[k];
        err += e[k] * e[k];
        spread += (measured[k] - mean) * (measured[k] - mean);
    }
    fit.nrmse_percent = spread > 0.0 ? 100.0 * (1.0 - std::sqrt(err / spread)) : 0.0;
    fit.residual_rms = std::sqrt(err / static_cast<double>(n));
    // Whiteness: the residual's autocorrelation at lags 1..25 against ±1.96/√N.
    double e_mean = 0.0;
    for (double v : e) e_mean += v;
    e_mean /= static_cast<double>(n);
    double r0 = 0.0;
    for (double v : e) r0 += (v - e_mean) * (v - e_mean);
    constexpr std::size_t kLags = 25;
    std::size_t outside = 0;
    const double bound = 1.96 / std::sqrt(static_cast<double>(n));
    for (std::size_t lag = 1; lag <= kLags && lag < n; ++lag) {
        double r = 0.0;
        for (std::size_t k = lag; k < n; ++k) r += (e[k] - e_mean) * (e[k - lag] - e_mean);
        if (r0 > 0.0 && std::abs(r / r0) > bound) ++outside;
    }
    fit.whiteness_outside = static_cast<double>(outside) / static_cast<double>(kLags);
    return fit;
}

std::vector<ChannelFit> channel_fits(const Problem& problem, const Data& data,
                                     const std::array<std::vector<double>, kChannelCount>& sim) {
    std::vector<ChannelFit> fits;
    for (Channel c : problem.used())
        fits.push_back(
            channel_fit(c, problem.sigma(c), data.of(c), sim[index(c)], problem.kept(c)));
    return fits;
}

void size_traces(const Problem& problem, std::size_t rows,
                 std::array<std::vector<double>, kChannelCount>& traces) {
    for (Channel c : problem.used()) traces[index(c)].assign(rows, 0.0);
}

}  // namespace

const ChannelInfo& channel_info(Channel channel) { return kChannels[index(channel)]; }

std::array<Channel, kChannelCount> all_channels() {
    return {Channel::Theta, Channel::ThetaDot, Channel::P1, Channel::P2, Channel::PL, Channel::Xv};
}

std::string Unknown::name() const {
    if (parameter) return std::string(parameter->key);
    return std::string("offset.") + channel_info(channel).key;
}

std::string estimable(const ParameterInfo& info) {
    static const char* const kFixed[] = {"d_v", "i_max", "theta_min", "theta_max", "g", "p_t"};
    for (const char* key : kFixed) {
        if (info.key == key)
            return std::string(info.key) +
                   " is not estimable (informative, a limit, gravity or the tank's pressure: "
                   "set it in the config)";
    }
    return {};
}

std::vector<char> off_the_rails(const std::vector<double>& y) {
    std::vector<char> kept(y.size(), 1);
    if (y.empty()) return kept;
    std::vector<double> sorted = y;
    std::sort(sorted.begin(), sorted.end());
    const double margin = 0.01 * (sorted.back() - sorted.front());
    // Readings equal to `rail`, and to the nearest distinct value inside it.
    const auto counts = [&sorted](bool top) {
        std::ptrdiff_t at = 0, next = 0;
        const double rail = top ? sorted.back() : sorted.front();
        double inner = rail;
        for (std::size_t k = 0; k < sorted.size(); ++k) {
            const double v = top ? sorted[sorted.size() - 1 - k] : sorted[k];
            if (v == rail) {
                ++at;
            } else if (next == 0 || v == inner) {
                inner = v;
                ++next;
            } else {
                break;
            }
        }
        return std::pair{at, next};
    };
    for (const bool top : {false, true}) {
        const auto [at, next] = counts(top);
        if (at < kRailSamples || at < kRailPileUp * (next + 1)) continue;
        const double rail = top ? sorted.back() : sorted.front();
        for (std::size_t k = 0; k < y.size(); ++k)
            if (std::abs(y[k] - rail) <= margin) kept[k] = 0;
    }
    return kept;
}

double noise_sigma(const std::vector<double>& y) {
    if (y.size() < 3) return 0.0;
    std::vector<double> d(y.size() - 2);
    for (std::size_t k = 1; k + 1 < y.size(); ++k)
        d[k - 1] = std::abs(y[k + 1] - 2.0 * y[k] + y[k - 1]);
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    // |N(0, 6σ²)|'s median is 0.6745·√6·σ.
    return d[d.size() / 2] / (0.6745 * std::sqrt(6.0));
}

namespace {

// The joint problem solved by GSL's trust-region Levenberg–Marquardt (the multilarge interface: JᵀJ
// is formed from the Jacobian's segment blocks, which the dense multifit interface would hold as an
// M × (P + S·L) matrix). Leaves the workspace at the last iterate; returns what stopped it and, in
// `message`, why in words.
struct Solved {
    gsl_multilarge_nlinear_workspace* w = nullptr;
    std::string stopped, message;
    int iterations = 0;
    Solved() = default;
    Solved(const Solved&) = delete;
    Solved& operator=(const Solved&) = delete;
    ~Solved() { reset(); }
    void reset() {
        if (w) gsl_multilarge_nlinear_free(w);
        w = nullptr;
        stopped.clear();
        message.clear();
        iterations = 0;
    }
};

void solve(const Problem& problem, Context& context, const Options& options,
           const std::vector<double>& start, Solved& out) {
    const std::size_t n = problem.size(), p = problem.total();
    gsl_multilarge_nlinear_fdf fdf{};
    fdf.f = gsl_f;
    fdf.df = gsl_df;
    fdf.fvv = nullptr;  // plain LM: no geodesic acceleration (docs/identify.md says why)
    fdf.n = n;
    fdf.p = p;
    fdf.params = &context;
    gsl_multilarge_nlinear_parameters parameters = gsl_multilarge_nlinear_default_parameters();
    parameters.trs = gsl_multilarge_nlinear_trs_lm;
    // The states are in units of about what the data resolve: no rescaling (Moré's keeps the
    // largest column norm ever seen, which a far start makes huge, and the steps stall).
    parameters.scale = gsl_multilarge_nlinear_scale_levenberg;
    out.w = gsl_multilarge_nlinear_alloc(gsl_multilarge_nlinear_trust, &parameters, n, p);
    gsl_vector_const_view v0 = gsl_vector_const_view_array(start.data(), p);
    gsl_error_handler_t* previous = gsl_set_error_handler_off();
    int status = gsl_multilarge_nlinear_init(&v0.vector, &fdf, out.w);
    out.stopped = "max_iterations";
    for (int iteration = 1; status == GSL_SUCCESS && iteration <= options.max_iterations;
         ++iteration) {
        status = gsl_multilarge_nlinear_iterate(out.w);
        out.iterations = iteration;
        const gsl_vector* f = gsl_multilarge_nlinear_residual(out.w);
        double chi2 = 0.0;
        gsl_blas_ddot(f, f, &chi2);
        if (options.progress) options.progress(iteration, 0.5 * chi2, context.evaluations);
        if (options.stop && options.stop->load()) {
            out.stopped = "cancelled";
            out.message = "cancelled after " + std::to_string(iteration) + " iterations";
            break;
        }
        if (context.refused_in_a_row >= kMaxRefused) {
            status = GSL_EDOM;
            break;
        }
        if (status == GSL_ENOPROG) {  // no step lowers the cost any more: a minimum
            out.stopped = "converged";
            status = GSL_SUCCESS;
            break;
        }
        int info = 0;
        if (status == GSL_SUCCESS &&
            gsl_multilarge_nlinear_test(kXtol, kGtol, 0.0, &info, out.w) == GSL_SUCCESS) {
            out.stopped = "converged";
            break;
        }
    }
    gsl_set_error_handler(previous);
    if (status == GSL_EDOM) {
        out.stopped = "out_of_range";
        out.message = context.out_of_range;
    } else if (status != GSL_SUCCESS) {
        out.stopped = "failed";
        out.message = std::string("GSL: ") + gsl_strerror(status);
    } else if (out.stopped == "max_iterations") {
        out.message =
            format("not converged in %d iterations (--max-iterations)", options.max_iterations);
    }
}

// The globals' block of (JᵀJ)⁻¹ with every segment's states eliminated (the Schur complement
// S = Σ AᵀA − AᵀC (CᵀC)⁻¹ CᵀA, A a segment's global columns, C its states'), and the reduced
// gradient g = Σ Aᵀr − AᵀC (CᵀC)⁻¹ Cᵀr; `state_solve[s]` keeps (CᵀC)⁻¹ for the states' step.
struct Reduced {
    Eigen::MatrixXd S;
    Eigen::VectorXd g;
    std::vector<Eigen::LDLT<Eigen::MatrixXd>> state_solve;
};

Reduced reduce(const Problem& p, const std::vector<Eigen::MatrixXd>& blocks, const double* r) {
    const auto G = static_cast<Eigen::Index>(p.unknowns()),
               L = static_cast<Eigen::Index>(p.local());
    Reduced out{Eigen::MatrixXd::Zero(G, G), Eigen::VectorXd::Zero(G), {}};
    for (std::size_t s = 0; s < p.segments(); ++s) {
        const Eigen::MatrixXd& B = blocks[s];
        const auto A = B.leftCols(G);
        const auto C = B.rightCols(L);
        const Eigen::Map<const Eigen::VectorXd> rs(r + p.offset_of(s), B.rows());
        out.state_solve.emplace_back(C.transpose() * C);
        const Eigen::MatrixXd CtA = C.transpose() * A;
        const Eigen::VectorXd Ctr = C.transpose() * rs;
        out.S += A.transpose() * A - CtA.transpose() * out.state_solve.back().solve(CtA);
        out.g += A.transpose() * rs - CtA.transpose() * out.state_solve.back().solve(Ctr);
    }
    return out;
}

// S⁻¹ through S's correlation form, whose eigenvalues below 1e-14 of the largest are raised
// to that: a direction the data cannot see gets a huge variance and a correlation near ±1,
// not a failed inversion.
Eigen::MatrixXd inverse_of(const Eigen::MatrixXd& S) {
    const Eigen::VectorXd d = S.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd R = d.asDiagonal() * S * d.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(R);
    const Eigen::VectorXd lambda = eig.eigenvalues().cwiseMax(1e-14 * eig.eigenvalues().maxCoeff());
    return d.asDiagonal() * eig.eigenvectors() * lambda.cwiseInverse().asDiagonal() *
           eig.eigenvectors().transpose() * d.asDiagonal();
}

// Undamped Gauss-Newton steps on the joint vector v from where the trust region stopped, with
// the states eliminated per segment and a halving line search. Levenberg-Marquardt's damping
// crawls along a narrow valley (β_e, k_v and c_li trade against each other) and GSL's step test
// then calls a point short of the minimum converged; a Gauss-Newton step crosses the valley's
// floor in one go. Returns the globals' (JᵀJ)⁻¹ at the last point.
Eigen::MatrixXd gauss_newton(const Problem& problem, Context& context, std::vector<double>& v,
                             const Options& options, int& iterations) {
    const std::size_t P = problem.unknowns(), L = problem.local(), M = problem.size();
    std::vector<double> r(M), trial(v.size()), r_trial(M);
    const auto cost_of = [](const std::vector<double>& f) {
        double c = 0.0;
        for (double x : f) c += x * x;
        return c;
    };
    problem.residuals(v.data(), r.data(), context.simulations);
    ++context.evaluations;
    double cost = cost_of(r);
    std::vector<Eigen::MatrixXd> blocks;
    for (int iteration = 0;; ++iteration) {
        problem.jacobian(v.data(), blocks, context.simulations);
        ++context.jacobians;
        const Reduced reduced = reduce(problem, blocks, r.data());
        const Eigen::MatrixXd inverse = inverse_of(reduced.S);
        if (iteration == kNewtonSteps || (options.stop && options.stop->load())) return inverse;
        const Eigen::VectorXd dz = -inverse * reduced.g;
        std::vector<Eigen::VectorXd> dx(problem.segments());
        for (std::size_t s = 0; s < problem.segments(); ++s) {
            const Eigen::MatrixXd& B = blocks[s];
            const Eigen::Map<const Eigen::VectorXd> rs(r.data() + problem.offset_of(s), B.rows());
            dx[s] = -reduced.state_solve[s].solve(
                B.rightCols(static_cast<Eigen::Index>(L)).transpose() *
                (rs + B.leftCols(static_cast<Eigen::Index>(P)) * dz));
        }
        bool taken = false;
        for (double step = 1.0; step > 1e-3 && !taken; step *= 0.5) {
            for (std::size_t j = 0; j < P; ++j)
                trial[j] = v[j] + step * dz[static_cast<Eigen::Index>(j)];
            for (std::size_t s = 0; s < problem.segments(); ++s)
                for (std::size_t i = 0; i < L; ++i)
                    trial[P + s * L + i] =
                        v[P + s * L + i] + step * dx[s][static_cast<Eigen::Index>(i)];
            if (!in_range(context, trial.data())) continue;
            problem.residuals(trial.data(), r_trial.data(), context.simulations);
            ++context.evaluations;
            const double now = cost_of(r_trial);
            if (now < cost) {
                taken = true;
                const bool gained = now < cost * (1.0 - 1e-9);
                v = trial;
                r = r_trial;
                cost = now;
                ++iterations;
                if (options.progress) options.progress(iterations, 0.5 * cost, context.evaluations);
                if (!gained) iteration = kNewtonSteps - 1;  // at the floor: one last Jacobian
            }
        }
        if (!taken) iteration = kNewtonSteps - 1;
    }
}

std::vector<double> start_vector(const Problem& problem, const std::vector<Unknown>& unknowns) {
    std::vector<double> v(problem.total());
    for (std::size_t j = 0; j < unknowns.size(); ++j) v[j] = problem.to_z(j, unknowns[j].start);
    problem.start_states(problem.point(v.data()).parameters, v.data());
    return v;
}

// With the parameters and offsets held, offsets are no unknowns: they come off the measured
// side, (model + c − y) = (model − (y − c)).
Data without_offsets(const Data& data, const std::array<double, kChannelCount>& offsets) {
    Data shifted = data;
    for (Channel c : all_channels())
        for (double& y : shifted.y[index(c)]) y -= offsets[index(c)];
    return shifted;
}

// A fit's options for the states alone, the parameters held at `parameters`.
Options held_at(const Options& options, const PlantParameters& parameters) {
    Options held = options;
    held.base = parameters;
    held.progress = nullptr;
    return held;
}

// The segments' states of v solved with its parameters held (the joint solver on the states
// alone).
void polish_states(const Data& data, const Problem& full, const Options& options,
                   std::vector<double>& v, int& simulations) {
    const std::size_t P = full.unknowns();
    const Problem::Point p = full.point(v.data());
    const Data shifted = without_offsets(data, p.offsets);
    Options inner = held_at(options, p.parameters);
    inner.max_iterations = 200;
    for (Channel c : full.used()) inner.sigma[index(c)] = full.sigma(c);
    const std::vector<Unknown> none;
    const Problem problem(shifted, none, inner);
    Context context{&problem, &none, {}, {}, 0, 0, 0, {}, 0};
    Solved solved;
    solve(problem, context, inner,
          std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(P), v.end()), solved);
    const gsl_vector* x = gsl_multilarge_nlinear_position(solved.w);
    std::copy(x->data, x->data + x->size, v.begin() + static_cast<std::ptrdiff_t>(P));
    simulations += context.simulations;
}

// One pass of the fit; `states` (SI, segment by segment) replaces the first guess if given.
Result fit_once(const Data& data, const std::vector<Unknown>& unknowns, const Options& options,
                const std::vector<double>* states) {
    const Problem problem(data, unknowns, options);
    const std::size_t P = unknowns.size(), M = problem.size(), T = problem.total();
    Context context{&problem, &unknowns, {}, {}, 0, 0, 0, {}, 0};
    std::vector<double> start = start_vector(problem, unknowns);
    if (states) {
        for (std::size_t i = 0; i < states->size(); ++i)
            start[P + i] = (*states)[i] / kStateScale[i % problem.local()];
    }
    if (!in_range(context, start.data())) throw std::invalid_argument(context.out_of_range);
    // The joint trust region stalls short of the minimum in the states (some segments are far
    // from linear in them): between joint solves the states are solved alone with the
    // parameters held, which converges, until a joint solve gains nothing more.
    Solved solved;
    int iterations = 0;
    double cost = std::numeric_limits<double>::infinity();
    for (int round = 0; round < kPolishRounds; ++round) {
        solved.reset();
        solve(problem, context, options, start, solved);
        iterations += solved.iterations;
        const gsl_vector* f = gsl_multilarge_nlinear_residual(solved.w);
        double now = 0.0;
        gsl_blas_ddot(f, f, &now);
        const bool gained = now < cost * (1.0 - 1e-9);
        cost = now;
        if (!gained || solved.stopped == "out_of_range" || solved.stopped == "cancelled" ||
            round + 1 == kPolishRounds)
            break;
        const gsl_vector* x = gsl_multilarge_nlinear_position(solved.w);
        start.assign(x->data, x->data + T);
        polish_states(data, problem, options, start, context.simulations);
    }
    Result result;
    result.stopped = solved.stopped;
    result.message = solved.message;
    result.segments = problem.segments();
    result.residuals = M;
    const gsl_vector* last = gsl_multilarge_nlinear_position(solved.w);
    std::vector<double> v(last->data, last->data + T);
    Eigen::MatrixXd covariance =
        Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(P), static_cast<Eigen::Index>(P));
    if (solved.stopped != "out_of_range" && solved.stopped != "cancelled")
        covariance = gauss_newton(problem, context, v, options, iterations);
    result.iterations = iterations;

    // The globals' block of the covariance (the free states marginalised), scaled by the
    // residual's χ² over the degrees of freedom (the free states take theirs).
    std::vector<double> residual(M);
    size_traces(problem, data.rows(), result.simulated);
    problem.residuals(v.data(), residual.data(), context.simulations, &result.simulated);
    for (double r : residual) result.chi2 += r * r;
    const double dof =
        static_cast<double>(M) - static_cast<double>(problem.masked()) - static_cast<double>(T);
    const double scale = dof > 0.0 ? result.chi2 / dof : 1.0;
    result.correlation.assign(P, std::vector<double>(P, 0.0));
    const auto at = [&covariance](std::size_t i, std::size_t j) {
        return covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    };
    for (std::size_t j = 0; j < P; ++j) {
        const double zj = v[j];
        const double sz = std::sqrt(std::max(0.0, at(j, j) * scale));
        Estimate e;
        e.name = unknowns[j].name();
        e.start = unknowns[j].start;
        e.value = problem.from_z(j, zj);
        if (unknowns[j].parameter) {
            e.std_error = e.value * sz;
            e.low95 = std::exp(zj - 1.96 * sz);
            e.high95 = std::exp(zj + 1.96 * sz);
        } else {
            const double s = problem.sigma(unknowns[j].channel);
            e.std_error = sz * s;
            e.low95 = e.value - 1.96 * e.std_error;
            e.high95 = e.value + 1.96 * e.std_error;
        }
        result.estimates.push_back(e);
        for (std::size_t i = 0; i < P; ++i) {
            const double d = std::sqrt(at(i, i) * at(j, j));
            result.correlation[i][j] = d > 0.0 ? at(i, j) / d : 0.0;
        }
    }
    result.channels = channel_fits(problem, data, result.simulated);
    result.evaluations = context.evaluations;
    result.jacobians = context.jacobians;
    result.simulations = context.simulations;
    for (std::size_t i = P; i < T; ++i)
        result.free_states.push_back(v[i] * kStateScale[(i - P) % problem.local()]);
    return result;
}

// Each channel whose σ was not given weighed by `fitted`'s residual RMS. An estimated σ reads
// the signal's own fast motion as noise (a valve at 100 Hz moves between samples).
Options reweighed(const Options& options, const Result& fitted, bool& changed) {
    Options out = options;
    changed = false;
    for (const ChannelFit& c : fitted.channels) {
        const std::size_t i = index(c.channel);
        if (std::isfinite(options.sigma[i])) continue;
        out.sigma[i] = c.residual_rms > 1e-6 * c.sigma ? c.residual_rms : c.sigma;
        changed = true;
    }
    return out;
}

bool ended_early(const Result& r) {
    return r.stopped == "out_of_range" || r.stopped == "cancelled";
}

std::vector<Unknown> starting_at(const std::vector<Unknown>& unknowns, const Result& fitted) {
    std::vector<Unknown> from = unknowns;
    for (std::size_t j = 0; j < unknowns.size(); ++j) from[j].start = fitted.estimates[j].value;
    return from;
}

void add_counts(Result& to, const Result& from) {
    to.iterations += from.iterations;
    to.evaluations += from.evaluations;
    to.jacobians += from.jacobians;
    to.simulations += from.simulations;
}

// Two passes: the second weighs the channels by the first's residuals, from its estimates.
Result two_passes(const Data& data, const std::vector<Unknown>& unknowns, const Options& options) {
    Result first = fit_once(data, unknowns, options, nullptr);
    bool reweigh = false;
    const Options second = reweighed(options, first, reweigh);
    if (!reweigh || ended_early(first)) return first;
    Result result = fit_once(data, starting_at(unknowns, first), second, &first.free_states);
    add_counts(result, first);
    return result;
}

// The first rows of a recording.
Data head_of(const Data& data, std::size_t rows) {
    Data head = data;
    head.u_a.resize(rows);
    for (auto& y : head.y)
        if (!y.empty()) y.resize(rows);
    return head;
}

}  // namespace

Result fit(const Data& data, const std::vector<Unknown>& unknowns, const Options& options) {
    if (unknowns.empty()) throw std::invalid_argument("no parameters to fit");
    // A long recording from a far start has minima a short one has not (a 20 s fit from Table 3
    // stopped with c_li at its floor, a 6 s one from there found the truth): its first
    // kWarmUpSegments are fitted first, and the whole recording from there, weighed by the
    // warm-up's residuals.
    const auto per = static_cast<std::size_t>(std::llround(options.segment_s / data.dt_s));
    Result result;
    if (data.rows() >= 2 * kWarmUpSegments * per) {
        const Result warm = two_passes(head_of(data, kWarmUpSegments * per), unknowns, options);
        if (ended_early(warm)) return warm;
        bool reweigh = false;
        const Options weighed = reweighed(options, warm, reweigh);
        result = fit_once(data, starting_at(unknowns, warm), weighed, nullptr);
        add_counts(result, warm);
    } else {
        result = two_passes(data, unknowns, options);
    }
    for (std::size_t j = 0; j < unknowns.size(); ++j) result.estimates[j].start = unknowns[j].start;
    // A minimum the model does not explain: θ's residual far from white. Its intervals would
    // be narrow and wrong, so the fit is not called converged.
    for (const ChannelFit& c : result.channels) {
        if (c.channel != Channel::Theta || !result.converged() || c.whiteness_outside <= 0.5)
            continue;
        result.stopped = "misfit";
        result.message = format(
            "the fit stopped where theta's residual is far from white (%.0f %% of lags 1..25 "
            "outside ±1.96/√N): the model does not explain the recording there and the "
            "intervals are not to be trusted; start nearer (e.g. from an earlier fit's --out) "
            "or check the recording's columns and delay",
            100.0 * c.whiteness_outside);
    }
    return result;
}

Validation validate(const Data& data, const PlantParameters& parameters,
                    const std::array<double, kChannelCount>& offsets, const Options& options) {
    const Options fixed = held_at(options, parameters);
    const std::vector<Unknown> none;
    Validation v;
    const Data shifted = without_offsets(data, offsets);
    // Multiple shooting: each segment's free states fitted, the parameters held.
    const Problem problem(shifted, none, fixed);
    Context context{&problem, &none, {}, {}, 0, 0, 0, {}, 0};
    Solved solved;
    solve(problem, context, fixed, start_vector(problem, none), solved);
    const gsl_vector* x = gsl_multilarge_nlinear_position(solved.w);
    std::vector<double> f(problem.size());
    size_traces(problem, data.rows(), v.shooting_simulated);
    problem.residuals(x->data, f.data(), context.simulations, &v.shooting_simulated);
    for (Channel c : problem.used())
        for (double& y : v.shooting_simulated[index(c)]) y += offsets[index(c)];
    v.shooting = channel_fits(problem, data, v.shooting_simulated);
    // Free run: the first segment's fitted states, then the whole recording open loop.
    Options whole = fixed;
    whole.segment_s = static_cast<double>(data.rows()) * data.dt_s;
    const Problem run(shifted, none, whole);
    auto plant = make_plant(options.plant_kind, parameters);
    auto integrator = make_integrator(options.integrator, plant->dimension());
    std::vector<double> f1(run.size());
    size_traces(run, data.rows(), v.free_simulated);
    run.simulate(*plant, *integrator, 0, problem.states_of(x->data, 0), run.valve_rows(parameters),
                 {}, f1.data(), &v.free_simulated);
    for (Channel c : run.used())
        for (double& y : v.free_simulated[index(c)]) y += offsets[index(c)];
    v.free_run = channel_fits(run, data, v.free_simulated);
    return v;
}

PlantParameters apply(const PlantParameters& base, const std::vector<Estimate>& estimates) {
    PlantParameters p = base;
    for (const Estimate& e : estimates)
        if (const ParameterInfo* info = find_parameter(e.name)) p.*info->member = e.value;
    return p;
}

std::array<double, kChannelCount> offsets_of(const std::vector<Estimate>& estimates) {
    std::array<double, kChannelCount> offsets{};
    for (const Estimate& e : estimates)
        for (Channel c : all_channels())
            if (e.name == std::string("offset.") + channel_info(c).key) offsets[index(c)] = e.value;
    return offsets;
}

}  // namespace hil::ident
