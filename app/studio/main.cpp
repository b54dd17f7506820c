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
    return QApplication::exec();
}
