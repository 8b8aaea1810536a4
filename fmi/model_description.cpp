#include "model_description.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <charconv>
#include <cstring>
#include <memory>

namespace hil::fmi {

namespace {

std::optional<std::string> attribute(const xmlNode* node, const char* name) {
    xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
    if (!value) return std::nullopt;
    std::string text(reinterpret_cast<const char*>(value));
    xmlFree(value);
    return text;
}

bool is(const xmlNode* node, const char* name) {
    return node->type == XML_ELEMENT_NODE &&
           std::strcmp(reinterpret_cast<const char*>(node->name), name) == 0;
}

std::optional<double> number(const std::optional<std::string>& text) {
    if (!text) return std::nullopt;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
    if (ec != std::errc() || end != text->data() + text->size()) return std::nullopt;
    return value;
}

// Silences libxml2's own printing: the error is reported once, in our words.
void quiet(void*, const char*, ...) {}

UnitDefinition read_unit(const xmlNode* unit) {
    UnitDefinition u;
    for (const xmlNode* b = unit->children; b; b = b->next) {
        if (!is(b, "BaseUnit")) continue;
        u.has_base = true;
        for (size_t i = 0; i < kBaseUnitNames.size(); ++i)
            if (const auto e = number(attribute(b, std::string(kBaseUnitNames[i]).c_str())))
                u.exponents[i] = int(*e);
        u.factor = number(attribute(b, "factor")).value_or(1.0);
        u.offset = number(attribute(b, "offset")).value_or(0.0);
    }
    return u;
}

struct TypeDefinition {
    std::string type, unit;
};

bool read_variable(const xmlNode* node, const std::map<std::string, TypeDefinition>& types,
                   ScalarVariable& v, std::string* error) {
    const auto name = attribute(node, "name");
    const auto vr = number(attribute(node, "valueReference"));
    if (!name || !vr || *vr < 0) {
        *error = "a ScalarVariable " + (name ? "\"" + *name + "\" " : std::string()) +
                 "lacks a name or a valueReference";
        return false;
    }
    v.name = *name;
    v.value_reference = unsigned(*vr);
    v.causality = attribute(node, "causality").value_or("local");
    v.variability = attribute(node, "variability").value_or("continuous");
    v.description = attribute(node, "description").value_or("");
    for (const xmlNode* t = node->children; t; t = t->next) {
        if (t->type != XML_ELEMENT_NODE) continue;
        v.type = reinterpret_cast<const char*>(t->name);
        if (const auto declared = attribute(t, "declaredType")) {
            const auto it = types.find(*declared);
            if (it != types.end()) v.unit = it->second.unit;
        }
        if (const auto unit = attribute(t, "unit")) v.unit = *unit;
        v.start = number(attribute(t, "start"));
        v.min = number(attribute(t, "min"));
        v.max = number(attribute(t, "max"));
        break;
    }
    if (v.type.empty()) {
        *error = "the ScalarVariable \"" + v.name + "\" has no type element (Real, Integer, ...)";
        return false;
    }
    return true;
}

}  // namespace

const ScalarVariable* ModelDescription::find(const std::string& name) const {
    for (const ScalarVariable& v : variables)
        if (v.name == name) return &v;
    return nullptr;
}

std::optional<ModelDescription> parse_model_description(const std::string& xml,
                                                        std::string* error) {
    xmlSetGenericErrorFunc(nullptr, quiet);
    const std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> doc(
        xmlReadMemory(xml.data(), int(xml.size()), "modelDescription.xml", nullptr,
                      XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
        xmlFreeDoc);
    if (!doc) {
        const xmlError* e = xmlGetLastError();
        std::string why = e && e->message ? e->message : "";
        while (!why.empty() && why.back() == '\n') why.pop_back();
        *error =
            "modelDescription.xml is not well-formed XML" +
            (why.empty() ? std::string() : " (line " + std::to_string(e->line) + ": " + why + ")");
        return std::nullopt;
    }
    const xmlNode* root = xmlDocGetRootElement(doc.get());
    if (!root || !is(root, "fmiModelDescription")) {
        *error = "modelDescription.xml's root element is not fmiModelDescription";
        return std::nullopt;
    }
    ModelDescription md;
    md.fmi_version = attribute(root, "fmiVersion").value_or("");
    if (md.fmi_version != "2.0" && !md.fmi_version.starts_with("2.0.")) {
        *error = "the FMU is FMI " + (md.fmi_version.empty() ? "(no fmiVersion)" : md.fmi_version) +
                 "; HIL Bench imports FMI 2.0 only (Co-Simulation)";
        return std::nullopt;
    }
    md.model_name = attribute(root, "modelName").value_or("");
    md.guid = attribute(root, "guid").value_or("");
    std::map<std::string, TypeDefinition> types;
    for (const xmlNode* n = root->children; n; n = n->next) {
        if (is(n, "CoSimulation")) {
            md.cs_model_identifier = attribute(n, "modelIdentifier").value_or("");
            md.can_handle_variable_step =
                attribute(n, "canHandleVariableCommunicationStepSize").value_or("") == "true";
        } else if (is(n, "ModelExchange")) {
            md.has_model_exchange = true;
        } else if (is(n, "UnitDefinitions")) {
            for (const xmlNode* u = n->children; u; u = u->next)
                if (is(u, "Unit"))
                    if (const auto name = attribute(u, "name")) md.units[*name] = read_unit(u);
        } else if (is(n, "TypeDefinitions")) {
            for (const xmlNode* t = n->children; t; t = t->next) {
                if (!is(t, "SimpleType")) continue;
                const auto name = attribute(t, "name");
                for (const xmlNode* e = t->children; e && name; e = e->next)
                    if (e->type == XML_ELEMENT_NODE)
                        types[*name] = {reinterpret_cast<const char*>(e->name),
                                        attribute(e, "unit").value_or("")};
            }
        } else if (is(n, "ModelVariables")) {
            for (const xmlNode* v = n->children; v; v = v->next) {
                if (!is(v, "ScalarVariable")) continue;
                ScalarVariable variable;
                if (!read_variable(v, types, variable, error)) return std::nullopt;
                md.variables.push_back(std::move(variable));
            }
        }
    }
    return md;
}

}  // namespace hil::fmi
