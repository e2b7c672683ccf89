#include "Recorder.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <charconv>

namespace magbench {
namespace {

void appendNumber(QByteArray& out, double v)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12);
    out.append(buf, r.ptr - buf);
}

} // namespace

Recorder::~Recorder()
{
    close();
}

bool Recorder::canCreate(const QString& csvPath, QString* error)
{
    const QFileInfo file(csvPath);
    const QFileInfo dir(file.absolutePath());
    QString why;
    if (file.isDir())
        why = QCoreApplication::translate("files", "it is a folder");
    else if (!dir.isDir())
        why = QCoreApplication::translate("files", "the folder %1 does not exist")
                  .arg(dir.filePath());
    else if (file.exists() ? !file.isWritable() : !dir.isWritable())
        why = QCoreApplication::translate("files", "permission denied");
    if (why.isEmpty())
        return true;
    if (error)
        *error =
            QCoreApplication::translate("files", "%1: cannot be written (%2)").arg(csvPath, why);
    return false;
}

bool Recorder::open(const QString& csvPath, QString* error)
{
    close();
    m_csv.setFileName(csvPath);
    m_bytes.setFileName(csvPath + QStringLiteral(".bytes"));
    if (!m_csv.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
        !m_bytes.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        if (error)
            *error =
                QCoreApplication::translate("files", "%1: cannot be written (%2)")
                    .arg(csvPath, m_csv.isOpen() ? m_bytes.errorString() : m_csv.errorString());
        m_csv.close();
        m_bytes.close();
        return false;
    }
    m_pending = "t,x,y,z,raw_x,raw_y,raw_z\n";
    m_samples = 0;
    m_error.clear();
    m_sinceFlush.start();
    if (!flush()) {
        if (error)
            *error = m_error;
        close();
        return false;
    }
    return true;
}

void Recorder::addNote(const QString& note)
{
    if (!m_csv.isOpen() || !m_error.isEmpty())
        return;
    QString line = note;
    for (QChar& c : line) {
        if (c.category() == QChar::Other_Control || c == QChar::LineSeparator ||
            c == QChar::ParagraphSeparator)
            c = QLatin1Char(' ');
    }
    m_pending += "# " + line.toUtf8() + '\n'; // notr
}

void Recorder::failed(const QFile& file)
{
    if (!m_error.isEmpty())
        return;
    m_error = QCoreApplication::translate("files",
                                          "%1: writing failed (%2); nothing more is written to it")
                  .arg(file.fileName(), file.errorString());
}

void Recorder::addBytes(QByteArrayView bytes)
{
    if (m_bytes.isOpen() && m_error.isEmpty() &&
        m_bytes.write(bytes.data(), bytes.size()) != bytes.size())
        failed(m_bytes);
    flushIfDue();
}

void Recorder::addSample(double t, const DecodedSample& s)
{
    if (!m_csv.isOpen() || !m_error.isEmpty())
        return;
    appendNumber(m_pending, t);
    for (int a = 0; a < 3; ++a) {
        m_pending.append(',');
        appendNumber(m_pending, s.nt[a]);
    }
    for (int a = 0; a < 3; ++a) {
        m_pending.append(',');
        appendNumber(m_pending, s.raw[a]);
    }
    m_pending.append('\n');
    ++m_samples;
    flushIfDue();
}

void Recorder::flushIfDue()
{
    if (m_sinceFlush.isValid() && m_sinceFlush.elapsed() >= kFlushMs)
        flush();
}

bool Recorder::flush()
{
    m_sinceFlush.restart();
    if (!m_error.isEmpty())
        return false;
    if (m_csv.isOpen() && !m_pending.isEmpty()) {
        if (m_csv.write(m_pending) != m_pending.size() || !m_csv.flush()) {
            failed(m_csv);
            return false;
        }
        m_pending.clear();
    }
    if (m_bytes.isOpen() && !m_bytes.flush()) {
        failed(m_bytes);
        return false;
    }
    return true;
}

void Recorder::close()
{
    flush();
    m_csv.close();
    m_bytes.close();
}

} // namespace magbench
