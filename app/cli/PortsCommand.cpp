#include "CliSupport.h"
#include "Commands.h"

#include "device/SerialLink.h"

namespace cli {

int runPorts(const QStringList& args)
{
    Parser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "cli::ports",
        "Lists the serial ports the system knows. Any other path (a pty, a symlink) can be given "
        "to record --port as it is."));
    int code = 0;
    if (!parse(parser, args, &code))
        return code;
    const auto ports = magbench::SerialLink::availablePorts();
    if (ports.isEmpty())
        out() << QCoreApplication::translate("cli::ports",
                                             "no serial ports found (a USB adapter not plugged "
                                             "in? a pty path can still be given by hand)")
              << Qt::endl;
    for (const auto& p : ports)
        out() << p.path << (p.description.isEmpty() ? QString() : "  " + p.description) << Qt::endl;
    return 0;
}

} // namespace cli
