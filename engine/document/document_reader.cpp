#include "engine/document/document_reader.h"

#include <algorithm>
#include <cmath>

namespace spine::engine {

using nlohmann::json;

json parseJson(const std::string& text) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        throw JsonSyntaxError(e.what());
    }
}

DocumentReader::DocumentReader(std::string origin, std::string prefix, Raise raise, Options options)
    : m_origin(std::move(origin)), m_prefix(std::move(prefix)), m_raise(raise), m_options(options) {
}

std::string DocumentReader::message(const std::string& field, const std::string& what) const {
    return m_origin + ": " + m_prefix + field + ": " + what;
}

void DocumentReader::fail(const std::string& field, const std::string& what) const {
    const std::string m = message(field, what);
    if (m_raise != nullptr) {
        m_raise(m);
    }
    throw DocumentError(m);
}

std::string DocumentReader::join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
}

std::string DocumentReader::item(const std::string& field, std::size_t i) {
    return field + "[" + std::to_string(i) + "]";
}

double DocumentReader::number(const json& j, const std::string& field) const {
    if (!j.is_number()) {
        fail(field, m_options.numberNamesFoundType
                        ? "expected a number, found " + std::string(j.type_name())
                        : std::string("expected a number"));
    }
    const double v = j.get<double>();
    if (!std::isfinite(v)) {
        fail(field, "not a finite number");
    }
    return v;
}

double DocumentReader::positive(const json& j, const std::string& field) const {
    const double v = number(j, field);
    if (!(v > 0)) {
        fail(field, "must be > 0");
    }
    return v;
}

int DocumentReader::integer(const json& j, const std::string& field, int lo, int hi) const {
    const double v = number(j, field);
    if (v != std::floor(v) || v < lo || v > hi) {
        fail(field,
             "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<int>(v);
}

bool DocumentReader::boolean(const json& j, const std::string& field) const {
    if (!j.is_boolean()) {
        fail(field, "expected true or false");
    }
    return j.get<bool>();
}

std::string DocumentReader::string(const json& j, const std::string& field) const {
    if (!j.is_string()) {
        fail(field, "expected a string");
    }
    return j.get<std::string>();
}

Eigen::Vector3d DocumentReader::vector3(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) {
        fail(field, "expected an array of 3 numbers");
    }
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
        v(k) = number(j[static_cast<std::size_t>(k)], item(field, static_cast<std::size_t>(k)));
    }
    return v;
}

const json& DocumentReader::object(const json& j, const std::string& field) const {
    if (!j.is_object()) {
        fail(field, m_options.objectNamesFoundType
                        ? "expected an object, found " + std::string(j.type_name())
                        : std::string("expected an object"));
    }
    return j;
}

void DocumentReader::allowKeys(const json& j, const std::string& field,
                               std::initializer_list<const char*> keys) const {
    object(j, field);
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (std::find_if(keys.begin(), keys.end(), [&](const char* k) { return it.key() == k; }) ==
            keys.end()) {
            std::string known;
            for (const char* k : keys) {
                known += (known.empty() ? "" : ", ") + std::string(k);
            }
            fail(join(field, it.key()), "unknown key (known: " + known + ")");
        }
    }
}

void DocumentReader::checkAgree(double si, double converted, const std::string& field,
                                const std::string& key) const {
    if (std::abs(si - converted) > 1e-12 * std::max(std::abs(si), std::abs(converted))) {
        fail(field, "disagrees with \"" + key +
                        "\" (the exact SI value written beside it; edit both or remove this key)");
    }
}

double DocumentReader::shown(const json& parent, const std::string& key, ShownUnit unit,
                             const std::string& fieldBase) const {
    const double v = siOfShown(unit, number(parent[key], join(fieldBase, key)));
    const std::string si = siKey(key);
    if (!parent.contains(si)) {
        return v;
    }
    const double exact = number(parent[si], join(fieldBase, si));
    checkAgree(exact, v, join(fieldBase, si), key);
    return exact;
}

Eigen::Vector3d DocumentReader::shownVector3(const json& parent, const std::string& key,
                                             ShownUnit unit, const std::string& fieldBase) const {
    Eigen::Vector3d v = vector3(parent[key], join(fieldBase, key));
    for (int k = 0; k < 3; ++k) {
        v(k) = siOfShown(unit, v(k));
    }
    const std::string si = siKey(key);
    if (!parent.contains(si)) {
        return v;
    }
    const Eigen::Vector3d exact = vector3(parent[si], join(fieldBase, si));
    for (int k = 0; k < 3; ++k) {
        checkAgree(exact(k), v(k), item(join(fieldBase, si), static_cast<std::size_t>(k)), key);
    }
    return exact;
}

void DocumentReader::requireShownBesideSi(const json& parent, const std::string& key,
                                          const std::string& fieldBase) const {
    if (parent.contains(siKey(key)) && !parent.contains(key)) {
        fail(join(fieldBase, siKey(key)), "given without \"" + key + "\"");
    }
}

} // namespace spine::engine
