#include "AxisNames.h"

#include <cstring>

namespace magbench::axisnames {
namespace {

// Name prefixes of a magnetometer axis, in order of preference should a header name several
// triples: "mx,my,mz" wins over "x,y,z". Accelerometer and gyro names ("ax", "gx") are none.
constexpr std::array<const char*, 7> kAxisPrefixes = {"m", "mag", "magn", "b", "b1", "", "field"};
constexpr std::array<const char*, 11> kUnitSuffixes = {
    "nt", "ut", "\xc2\xb5t", "mg", "g", "gauss", "mgauss", "t", "counts", "lsb", "raw"};

bool isBlank(char c)
{
    return c == ' ' || c == '\t';
}

char lower(char c)
{
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

bool equalsLower(QByteArrayView text, const char* word)
{
    const auto n = static_cast<qsizetype>(std::strlen(word));
    if (text.size() != n)
        return false;
    for (qsizetype i = 0; i < n; ++i) {
        if (lower(text[i]) != word[i])
            return false;
    }
    return true;
}

QByteArrayView trimmed(QByteArrayView s)
{
    while (!s.isEmpty() && isBlank(s.front()))
        s = s.sliced(1);
    while (!s.isEmpty() && isBlank(s.back()))
        s.chop(1);
    return s;
}

/// 3·(prefix index) + axis for a name such as "mx", "Mag_Y" or "B1z_nT"; -1 if it names no axis.
int axisCode(QByteArrayView name)
{
    name = unquoted(name);
    // A unit suffix ("_nT", "[uT]", "(G)") says nothing about the axis.
    for (qsizetype i = name.size() - 1; i > 0; --i) {
        const char c = name[i];
        if (c != '_' && c != '[' && c != '(')
            continue;
        QByteArrayView unit = name.sliced(i + 1);
        while (!unit.isEmpty() &&
               (unit.back() == ']' || unit.back() == ')' || isBlank(unit.back())))
            unit.chop(1);
        for (const char* u : kUnitSuffixes) {
            if (equalsLower(unit, u)) {
                name.truncate(i);
                break;
            }
        }
        break;
    }
    char buf[16];
    int n = 0;
    for (const char c : name) {
        if (c == '_' || c == '.' || c == '-' || isBlank(c))
            continue;
        if (n == static_cast<int>(sizeof buf))
            return -1;
        buf[n++] = lower(c);
    }
    if (n == 0 || buf[n - 1] < 'x' || buf[n - 1] > 'z')
        return -1;
    const QByteArrayView prefix(buf, n - 1);
    for (std::size_t g = 0; g < kAxisPrefixes.size(); ++g) {
        if (prefix == QByteArrayView(kAxisPrefixes[g]))
            return static_cast<int>(g) * 3 + (buf[n - 1] - 'x');
    }
    return -1;
}

} // namespace

QByteArrayView unquoted(QByteArrayView name)
{
    name = trimmed(name);
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
        name = trimmed(name.sliced(1, name.size() - 2));
    return name;
}

std::optional<std::array<int, 3>> columns(const std::vector<QByteArrayView>& names)
{
    std::array<std::array<int, 3>, kAxisPrefixes.size()> found;
    for (auto& g : found)
        g = {-1, -1, -1};
    for (std::size_t i = 0; i < names.size(); ++i) {
        const int code = axisCode(names[i]);
        if (code >= 0 && found[code / 3][code % 3] < 0)
            found[code / 3][code % 3] = static_cast<int>(i);
    }
    for (const auto& g : found) {
        if (g[0] >= 0 && g[1] >= 0 && g[2] >= 0)
            return g;
    }
    return std::nullopt;
}

} // namespace magbench::axisnames
