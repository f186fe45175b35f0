// SPDX-License-Identifier: GPL-3.0-or-later
#include "caseFixture.hpp"

#include <filesystem>
#include <stdexcept>

namespace mps::test
{

namespace
{

std::string header(const std::string& cls, const std::string& object)
{
    return
        "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " + cls
      + ";\n    object      " + object + ";\n}\n"
        "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

} // namespace

CaseFixture::CaseFixture()
{
    files["system/tankDict"] = header("dictionary", "tankDict") +
        "shape           chamfered;\n"
        "length          0.834;\n"
        "breadth         0.664;\n"
        "height          0.477;\n"
        "lowerChamfer    (0.06 0.06);\n"
        "upperChamfer    (0.17 0.17);\n"
        "fillDepth       #eval{ 0.7*$height };\n"
        "dimension       3;\n"
        "cellSize        0.005;\n"
        "particleSpacing 0.01;\n";
    files["constant/transportProperties"] = header("dictionary", "transportProperties") +
        "phases (water air);\n\n"
        "water\n{\n    transportModel  Newtonian;\n    nu              [0 2 -1 0 0 0 0] 1e-06;\n"
        "    rho             [1 -3 0 0 0 0 0] 998.2;\n}\n\n"
        "air\n{\n    transportModel  Newtonian;\n    nu              1.48e-05;\n    rho             1;\n}\n\n"
        "sigma           0.07;\n";
    files["constant/g"] = header("uniformDimensionedVectorField", "g") +
        "dimensions      [0 1 -2 0 0 0 0];\n"
        "value           (0 0 -9.81);\n";
    files["system/controlDict"] = header("dictionary", "controlDict") +
        "application     sloshingFoam;\n"
        "startFrom       startTime;\n"
        "startTime       0;\n"
        "stopAt          endTime;\n"
        "endTime         2.5;\n"
        "deltaT          1e-4;\n"
        "writeControl    adjustable;\n"
        "writeInterval   0.05;\n"
        "adjustTimeStep  yes;\n"
        "maxCo           0.15;\n"
        "maxDeltaT       1e-3;\n"
        "\n"
        "functions\n{\n"
        "    tankProbes\n    {\n"
        "        type            tankProbes;\n"
        "        libs            (\"libtankFunctionObjects.so\");\n"
        "        fields          (p);\n"
        "        patches         (walls);\n"
        "        sensorDiameter  0;\n"
        "        sampleRate      20000;\n"
        "        sensors\n        {\n"
        "            P1  { location (0 0.332 0.25); }\n"
        "            P2  { location (0 0.332 0.35); }\n"
        "        }\n"
        "    }\n"
        "    waveGauges\n    {\n"
        "        type            tankWaveGauges;\n"
        "        gauges\n        {\n"
        "            G1  { location (0.05 0.332 0); }\n"
        "        }\n"
        "    }\n"
        "    minMax\n    {\n        type fieldMinMax;\n        fields (U);\n    }\n"
        "}\n";
    files["system/mpsDict"] = header("dictionary", "mpsDict") +
        "numberDensityRadius   2.1;\n"
        "laplacianRadius       3.1;\n"
        "sourceBlending        0.02;\n"
        "surfaceThreshold      0.8;\n"
        "surfaceUpperThreshold 0.95;\n"
        "surfaceVectorRatio    0.8;\n"
        "surfaceConeAngle      40;\n"
        "surfacePressure       zero;\n"
        "collisionDistance     0.45;\n"
        "maxCo                 0.12;\n"
        "surfaceMaxCo       0.4;\n"
        "collisionRestitution  0.3;\n"
        "dummyLayers           3;\n"
        "sensorFitRadius       2.5;\n"
        "pressureSolver\n{\n    tolerance       1e-9;\n    maxIter         500;\n"
        "    preconditioner  diagonal;\n    deflation       6;\n}\n";
    files["constant/dynamicMeshDict"] = header("dictionary", "dynamicMeshDict") +
        "dynamicFvMesh   dynamicMotionSolverFvMesh;\n"
        "motionSolver    solidBody;\n"
        "solidBodyMotionFunction pitchMotion;\n"
        "pitchMotionCoeffs\n{\n"
        "    origin      (0.417 0.332 0.229);\n"
        "    axis        (0 1 0);\n"
        "    amplitude   12;\n"
        "    frequency   0.85;\n"
        "}\n";
}

void CaseFixture::edit(const std::string& file, const std::string& from, const std::string& to)
{
    std::string& text = files.at(file);
    const std::size_t at = text.find(from);
    if (at == std::string::npos)
    {
        throw std::logic_error("test: '" + from + "' not in " + file);
    }
    text.replace(at, from.size(), to);
}

std::string CaseFixture::write()
{
    for (const auto& [file, text] : files)
    {
        const std::string p = path(file);
        std::error_code ignored;
        std::filesystem::remove(p, ignored);
        if (!text.empty())
        {
            writeFile(p, text);
        }
    }
    return folder_.path();
}

} // namespace mps::test
