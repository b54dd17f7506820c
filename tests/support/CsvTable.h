#pragma once
// A curves CSV as the tests read it back (the files `coart analyze --out`, `coart take export` and the synthetic
// actor's truth.csv write: a header, then plain numeric cells without quoting): the column index by name and
// the rows split on commas.
#include <QByteArray>
#include <QFile>
#include <QMap>
#include <QString>
#include <QStringList>

namespace coart::test {

struct CsvTable {
    QMap<QString, int> column;
    QList<QStringList> rows;
    double value(int row, const QString& name) const { return rows[row][column.value(name)].toDouble(); }
};

/// An empty table when the file cannot be read.
inline CsvTable readCsvTable(const QString& path)
{
    CsvTable t;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return t;
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    const QStringList header = QString::fromUtf8(lines.value(0)).split(',');
    for (int i = 0; i < header.size(); ++i)
        t.column[header[i].trimmed()] = i;
    for (int i = 1; i < lines.size(); ++i)
        t.rows.append(QString::fromUtf8(lines[i]).split(','));
    return t;
}

} // namespace coart::test
