#include "config_adaptation.h"

#include "core/controllers/adaptive_backstepping.h"

namespace hil::app {

using namespace Qt::StringLiterals;

void read_adaptation(ObjectReader& controller, RunConfig& c) {
    const QJsonObject object = controller.object(u"adaptation"_s);
    ObjectReader r(object, controller.path_of("adaptation"), controller.errors());
    const AdaptiveBacksteppingController::Estimates start =
        AdaptiveBacksteppingController::initial_estimates(controller_model(c));
    const std::span<const EstimateInfo> estimates = adaptive_estimates();
    for (std::size_t i = 0; i < estimates.size(); ++i) {
        const EstimateInfo& e = estimates[i];
        const QString key = qt_text(e.key);
        Range& bounds = c.adaptation.range[i];
        if (r.has(key)) {
            const QJsonObject one = r.object(key);
            ObjectReader b(one, r.path_of(key), r.errors());
            const QString unit = qt_text(e.unit);
            bounds.min = b.number(u"min"_s, bounds.min, e.default_bounds, unit);
            bounds.max = b.number(u"max"_s, bounds.max, e.default_bounds, unit);
            b.finish("an estimate's bounds (allowed: min, max)");
            if (!(bounds.min < bounds.max)) {
                r.errors().add(r.path_of(key),
                               QString("min %1 is not below max %2")
                                   .arg(number_text(bounds.min), number_text(bounds.max)));
            }
        }
        // The estimates start from the model: a model outside the bounds is a contradiction.
        if (!bounds.contains(start[i])) {
            r.errors().add(r.path_of(key),
                           QString("the controller's model starts %1 at %2 %3, outside its bounds "
                                   "[%4, %5]: widen them or change the model")
                               .arg(key, number_text(start[i]), qt_text(e.unit),
                                    number_text(bounds.min), number_text(bounds.max)));
        }
    }
    QStringList names;
    for (const EstimateInfo& e : estimates) names << qt_text(e.key);
    r.finish("the adaptation's bounds (allowed: " + names.join(", ") + ")");
}

QJsonObject adaptation_json(const AdaptationBounds& bounds) {
    QJsonObject out;
    const std::span<const EstimateInfo> estimates = adaptive_estimates();
    for (std::size_t i = 0; i < estimates.size(); ++i) {
        out[qt_text(estimates[i].key)] =
            QJsonObject{{"min", bounds.range[i].min}, {"max", bounds.range[i].max}};
    }
    return out;
}

}  // namespace hil::app
