#include "export/jsonrows.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>

namespace spoonbot {
namespace {

constexpr int kIndent = 2; //!< [spaces] per level

//! Qt's own compact text of a plain value (its number format and string escapes).
QByteArray plainText(const QJsonValue &value)
{
    const QByteArray wrapped = QJsonDocument(QJsonArray{value}).toJson(QJsonDocument::Compact);
    return wrapped.mid(1, wrapped.size() - 2);
}

void write(QByteArray &out, const QJsonValue &value, int depth)
{
    const QByteArray inner((depth + 1) * kIndent, ' ');
    const QByteArray outer(depth * kIndent, ' ');
    if (value.isObject()) {
        const QJsonObject object = value.toObject();
        if (object.isEmpty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        for (auto it = object.begin(); it != object.end(); ++it) {
            out += inner + plainText(it.key()) + ": ";
            write(out, it.value(), depth + 1);
            out += std::next(it) == object.end() ? "\n" : ",\n";
        }
        out += outer + '}';
        return;
    }
    if (value.isArray()) {
        const QJsonArray array = value.toArray();
        const bool plain = std::none_of(array.begin(), array.end(),
                                        [](const QJsonValue &v) { return v.isArray() || v.isObject(); });
        if (plain) {
            out += QJsonDocument(array).toJson(QJsonDocument::Compact);
            return;
        }
        out += "[\n";
        for (qsizetype i = 0; i < array.size(); ++i) {
            out += inner;
            write(out, array.at(i), depth + 1);
            out += i + 1 == array.size() ? "\n" : ",\n";
        }
        out += outer + ']';
        return;
    }
    out += plainText(value);
}

} // namespace

QByteArray toJsonRows(const QJsonObject &object)
{
    QByteArray out;
    write(out, object, 0);
    return out + '\n';
}

} // namespace spoonbot
