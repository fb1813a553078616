// Reading a JSON document with messages that name the place: "<origin>: <prefix><field>: <what>",
// e.g. "knee.slproj: cases[1].loads[0].force_N: expected an array of 3 numbers". The readers of
// the spine spec, the load case, the radiograph study and the project all read through it; each
// throws its own error type (Raise) with the message this reader composes.
//
// Field paths: "a.b" for a key, "a[3]" for an array item (join, item). Syntax errors come from
// parseJson with the parser's own text (which names the line and column or the byte).
#pragma once

#include "engine/document/exact_decimal.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <stdexcept>
#include <string>

namespace spine::engine {

/// A document that is not JSON; what() is the parser's message (with the line and column).
class JsonSyntaxError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Parses JSON text. Throws JsonSyntaxError.
nlohmann::json parseJson(const std::string& text);

/// The default error of a DocumentReader without a Raise.
class DocumentError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// How a DocumentReader words its type errors (the formats differ; their messages are kept).
struct DocumentReaderOptions {
    /// "expected a number, found string" instead of "expected a number".
    bool numberNamesFoundType = false;
    /// "expected an object, found array" instead of "expected an object".
    bool objectNamesFoundType = false;
};

class DocumentReader {
public:
    /// Throws the format's error with the composed message (must not return).
    using Raise = void (*)(const std::string& message);
    using Options = DocumentReaderOptions;

    explicit DocumentReader(std::string origin, std::string prefix = {}, Raise raise = nullptr,
                            Options options = {});

    const std::string& origin() const { return m_origin; }
    const std::string& prefix() const { return m_prefix; }

    /// "<origin>: <prefix><field>: <what>".
    std::string message(const std::string& field, const std::string& what) const;
    [[noreturn]] void fail(const std::string& field, const std::string& what) const;

    /// "field.key" ("key" when field is empty) and "field[i]".
    static std::string join(const std::string& field, const std::string& key);
    static std::string item(const std::string& field, std::size_t i);

    /// A finite number ("expected a number", "not a finite number").
    double number(const nlohmann::json& j, const std::string& field) const;
    /// A number > 0 ("must be > 0").
    double positive(const nlohmann::json& j, const std::string& field) const;
    /// A whole number in [lo, hi] ("expected an integer in [lo, hi]").
    int integer(const nlohmann::json& j, const std::string& field, int lo, int hi) const;
    bool boolean(const nlohmann::json& j, const std::string& field) const;
    std::string string(const nlohmann::json& j, const std::string& field) const;
    /// An array of 3 finite numbers ("expected an array of 3 numbers").
    Eigen::Vector3d vector3(const nlohmann::json& j, const std::string& field) const;
    /// `j` itself when it is an object ("expected an object").
    const nlohmann::json& object(const nlohmann::json& j, const std::string& field) const;
    /// An object whose keys are all among `keys` ("unknown key (known: a, b)").
    void allowKeys(const nlohmann::json& j, const std::string& field,
                   std::initializer_list<const char*> keys) const;

    /// The SI value of parent[key], shown in `unit`, or of parent[key + "_si"] when present (the
    /// rule of exact_decimal.h: it must agree with the shown value). Field paths are
    /// join(fieldBase, key). parent must contain key.
    double shown(const nlohmann::json& parent, const std::string& key, ShownUnit unit,
                 const std::string& fieldBase) const;
    Eigen::Vector3d shownVector3(const nlohmann::json& parent, const std::string& key,
                                 ShownUnit unit, const std::string& fieldBase) const;
    /// Fails when parent has key + "_si" but not key ("given without \"key\"").
    void requireShownBesideSi(const nlohmann::json& parent, const std::string& key,
                              const std::string& fieldBase) const;

private:
    void checkAgree(double si, double converted, const std::string& field,
                    const std::string& key) const;

    std::string m_origin;
    std::string m_prefix;
    Raise m_raise = nullptr;
    Options m_options;
};

} // namespace spine::engine
