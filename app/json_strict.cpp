#include "json_strict.h"

#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QList>

#include "input_file.h"

namespace hil::app {

namespace {

// A string token's text, escapes decoded (so "\u0061" and "a" are the same key).
QString decoded(const QByteArray& token) {
    if (!token.contains('\\')) return QString::fromUtf8(token.mid(1, token.size() - 2));
    const QJsonDocument doc = QJsonDocument::fromJson("[" + token + "]");
    return doc.array().at(0).toString();
}

struct Scope {
    bool object = false;
    bool expect_key = false;  // object: the next string is a key
    QHash<QString, int> lines;
};

}  // namespace

QString strict_json_problem(const QByteArray& bytes) {
    QList<Scope> scopes;
    int line = 1;
    qsizetype line_start = 0;
    for (qsizetype i = 0; i < bytes.size(); ++i) {
        const char c = bytes[i];
        if (c == '\n') {
            ++line;
            line_start = i + 1;
        } else if (c == '{' || c == '[') {
            scopes.append({c == '{', c == '{', {}});
        } else if (c == '}' || c == ']') {
            if (!scopes.isEmpty()) scopes.removeLast();
        } else if (c == ',') {
            if (!scopes.isEmpty() && scopes.last().object) scopes.last().expect_key = true;
        } else if (c == '"') {
            const qsizetype start = i;
            for (++i; i < bytes.size() && bytes[i] != '"'; ++i) {
                const auto byte = static_cast<unsigned char>(bytes[i]);
                if (byte < 0x20) {
                    const QString what =
                        byte == 0
                            ? QString("a NUL byte")
                            : QString("a raw control character 0x%1").arg(byte, 2, 16, QChar('0'));
                    return QString(
                               "%1:%2: %3 inside a string (text may not hold control "
                               "characters)")
                        .arg(line)
                        .arg(i - line_start + 1)
                        .arg(what);
                }
                if (bytes[i] == '\\') ++i;
            }
            const QByteArray token = bytes.mid(start, i - start + 1);
            if (token.contains("\\u0000") && decoded(token).contains(QChar(0))) {
                return QString("%1:%2: a NUL character (\\u0000) inside a string")
                    .arg(line)
                    .arg(start - line_start + 1);
            }
            if (scopes.isEmpty() || !scopes.last().object || !scopes.last().expect_key) continue;
            Scope& scope = scopes.last();
            scope.expect_key = false;
            const QString key = decoded(token);
            const auto first = scope.lines.constFind(key);
            if (first != scope.lines.constEnd()) {
                return QString(
                           "%1:%2: duplicate key \"%3\" (first at line %4): each key may "
                           "appear once in an object")
                    .arg(line)
                    .arg(start - line_start + 1)
                    .arg(key)
                    .arg(first.value());
            }
            scope.lines.insert(key, line);
        }
    }
    return {};
}

std::optional<QJsonObject> parse_json_object(const QByteArray& bytes, const QString& path,
                                             QStringList* errors) {
    QJsonParseError parse_error;
    const QJsonDocument document = QJsonDocument::fromJson(bytes, &parse_error);
    if (parse_error.error != QJsonParseError::NoError || !document.isObject()) {
        const QByteArray before = bytes.left(parse_error.offset);
        const int line = before.count('\n') + 1;
        const int column = parse_error.offset - (before.lastIndexOf('\n') + 1) + 1;
        const QString why = parse_error.error != QJsonParseError::NoError
                                ? parse_error.errorString()
                                : QString("the top level must be an object {...}");
        errors->append(
            QString("%1:%2:%3: malformed JSON: %4").arg(path).arg(line).arg(column).arg(why));
        return std::nullopt;
    }
    if (const QString problem = strict_json_problem(bytes); !problem.isEmpty()) {
        errors->append(path + ":" + problem);
        return std::nullopt;
    }
    return document.object();
}

std::optional<QJsonObject> read_json_file(const QString& path, qint64 max_bytes,
                                          const QString& what, QStringList* errors) {
    QString read_error;
    const std::optional<QByteArray> bytes = read_input_file(path, max_bytes, &read_error);
    if (!bytes) {
        errors->append("cannot read " + what + " " + read_error);
        return std::nullopt;
    }
    return parse_json_object(*bytes, path, errors);
}

qsizetype control_character_at(const QString& text) {
    for (qsizetype i = 0; i < text.size(); ++i) {
        const char16_t c = text[i].unicode();
        if (c < 0x20 || c == 0x7f) return i;
    }
    return -1;
}

QString control_character_problem(const QString& text, qsizetype at) {
    return QString(
               "the control character U+%1 at character %2; text may not hold control "
               "characters")
        .arg(QString::number(text[at].unicode(), 16).toUpper().rightJustified(4, '0'))
        .arg(at + 1);
}

}  // namespace hil::app
