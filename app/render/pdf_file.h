// The one way the PDF outputs are written (write_pdf.h): Qt's PDF writer at 1200 dpi with no
// margins, its title and creator set, into a temporary file renamed over the target once `paint`
// has drawn every page (QSaveFile), like every other output.
#pragma once

#include "diagnostics/diagnostic.h"

#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QString>

#include <functional>
#include <string>

namespace sf::render {

// False, with a Code::Io error naming `path`, when the file cannot be opened, Qt cannot paint on
// it, or it cannot be committed; nothing is left at `path` then.
bool writePdfFile(const std::string& path, const QString& title, const QPageSize& page, Diagnostics& diag,
                  const std::function<void(QPdfWriter&, QPainter&)>& paint);

}  // namespace sf::render
