// coart-studio — the CoArt Studio desktop application.
#include "ui/MainWindow.h"

#include <QApplication>

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName("CoArt Studio");
    QApplication::setOrganizationName("CoArt");
    coart::ui::MainWindow window;
    window.show();
    if (argc > 1)
        window.openProject(QString::fromLocal8Bit(argv[1]));
    return QApplication::exec();
}
