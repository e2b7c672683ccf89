#include "PseudoTerminal.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <QCoreApplication>

namespace magbench {
namespace {

int baudOf(speed_t s)
{
    switch (s) {
    case B1200:
        return 1200;
    case B2400:
        return 2400;
    case B4800:
        return 4800;
    case B9600:
        return 9600;
    case B19200:
        return 19200;
    case B38400:
        return 38400;
    case B57600:
        return 57600;
    case B115200:
        return 115200;
    case B230400:
        return 230400;
    case B460800:
        return 460800;
    case B921600:
        return 921600;
    default:
        return 0;
    }
}

} // namespace

PseudoTerminal::PseudoTerminal()
{
    m_master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (m_master < 0 || grantpt(m_master) != 0 || unlockpt(m_master) != 0) {
        m_error = QCoreApplication::translate("sim", "cannot create a pseudo-terminal: %1")
                      .arg(strerror(errno));
        close();
        return;
    }
    char name[128] = {};
    if (ptsname_r(m_master, name, sizeof name) != 0) {
        m_error = QCoreApplication::translate("sim", "cannot name the pseudo-terminal: %1")
                      .arg(strerror(errno));
        close();
        return;
    }
    m_slavePath = QString::fromLocal8Bit(name);
    m_slave = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (m_slave < 0) {
        m_error = QCoreApplication::translate("sim", "cannot open %1: %2")
                      .arg(m_slavePath, strerror(errno));
        close();
        return;
    }
    termios t{};
    tcgetattr(m_slave, &t);
    cfmakeraw(&t);
    cfsetispeed(&t, B115200);
    cfsetospeed(&t, B115200);
    tcsetattr(m_slave, TCSANOW, &t);
}

PseudoTerminal::~PseudoTerminal()
{
    close();
}

void PseudoTerminal::close()
{
    if (m_slave >= 0)
        ::close(m_slave);
    if (m_master >= 0)
        ::close(m_master);
    m_slave = m_master = -1;
}

bool PseudoTerminal::writeAll(const QByteArray& bytes, int timeoutMs)
{
    qsizetype done = 0;
    while (m_master >= 0 && done < bytes.size()) {
        const ssize_t n =
            ::write(m_master, bytes.constData() + done, static_cast<size_t>(bytes.size() - done));
        if (n > 0) {
            done += n;
            continue;
        }
        if (n < 0 && errno != EAGAIN && errno != EINTR)
            return false;
        pollfd p{m_master, POLLOUT, 0};
        if (poll(&p, 1, timeoutMs) <= 0)
            return false; // nobody reads: the buffer stays full
    }
    return m_master >= 0;
}

void PseudoTerminal::discardUnread()
{
    if (m_master >= 0)
        ::tcflush(m_master, TCIOFLUSH);
}

QByteArray PseudoTerminal::read(long long timeoutUs)
{
    if (m_master < 0)
        return {};
    pollfd p{m_master, POLLIN, 0};
    // ppoll: a sample period at 1 kHz is shorter than poll()'s millisecond.
    const timespec wait{static_cast<time_t>(timeoutUs / 1000000),
                        static_cast<long>(timeoutUs % 1000000) * 1000};
    if (ppoll(&p, 1, &wait, nullptr) <= 0 || !(p.revents & POLLIN))
        return {};
    QByteArray out;
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(m_master, buf, sizeof buf);
        if (n <= 0)
            break;
        out.append(buf, n);
    }
    return out;
}

int PseudoTerminal::clientBaud() const
{
    termios t{};
    if (m_slave < 0 || tcgetattr(m_slave, &t) != 0)
        return 0;
    return baudOf(cfgetospeed(&t));
}

} // namespace magbench
