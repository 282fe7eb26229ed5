// What every test of the project shares: where the sample scenes and test data are,
// and how a failed image comparison is saved for a person to look at.
#pragma once

#include "image/Image.h"

#include <QString>

namespace rt::test {

// The project's source folder, scenes/ and tests/data/.
QString sourceDir();
QString scenesDir();
QString testDataDir();

// build/test-output/<test name>/, created on first use.
QString outputDir();

// Writes <name>-rendered.exr, <name>-expected.exr and <name>-difference.png (x10)
// into outputDir() and returns the folder, for the failure message.
QString saveFailedComparison(const QString &name, const Image &rendered, const Image &expected);

}  // namespace rt::test
