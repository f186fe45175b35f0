// SPDX-License-Identifier: GPL-3.0-or-later
#include "snapshotFile.hpp"
#include "testFiles.hpp"
#include "xdmfIndex.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>

using namespace mps;
using mps::test::errorOf;
using mps::test::filesIn;
using mps::test::readFile;
using mps::test::TemporaryFolder;
using mps::test::writeFile;

namespace
{

Particles randomParticles(std::size_t n, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    Particles p;
    for (std::size_t i = 0; i < n; ++i)
    {
        p.add(static_cast<ParticleType>(i % 3), u(random), u(random), u(random));
        p.x[i] += 1e-3*u(random);   // moved away from where it was built
        p.u[i] = u(random);
        p.v[i] = u(random);
        p.w[i] = u(random);
        p.p[i] = 1e4*u(random);
        p.numberDensity[i] = 10 + u(random);
        p.surface[i] = static_cast<std::uint8_t>(i % 2);
    }
    return p;
}

template<class T>
bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size()*sizeof(T)) == 0);
}

void expectIdentical(const Particles& a, const Particles& b)
{
    EXPECT_TRUE(bitwiseEqual(a.x, b.x));
    EXPECT_TRUE(bitwiseEqual(a.y, b.y));
    EXPECT_TRUE(bitwiseEqual(a.z, b.z));
    EXPECT_TRUE(bitwiseEqual(a.u, b.u));
    EXPECT_TRUE(bitwiseEqual(a.v, b.v));
    EXPECT_TRUE(bitwiseEqual(a.w, b.w));
    EXPECT_TRUE(bitwiseEqual(a.p, b.p));
    EXPECT_TRUE(bitwiseEqual(a.numberDensity, b.numberDensity));
    EXPECT_TRUE(bitwiseEqual(a.type, b.type));
    EXPECT_TRUE(bitwiseEqual(a.surface, b.surface));
    EXPECT_TRUE(bitwiseEqual(a.x0, b.x0));
    EXPECT_TRUE(bitwiseEqual(a.y0, b.y0));
    EXPECT_TRUE(bitwiseEqual(a.z0, b.z0));
}

// Tags open and close in order: a minimal well-formedness check
bool tagsBalance(const std::string& xml)
{
    std::vector<std::string> open;
    for (std::size_t i = xml.find('<'); i != std::string::npos; i = xml.find('<', i + 1))
    {
        const std::size_t end = xml.find('>', i);
        if (end == std::string::npos)
        {
            return false;
        }
        const std::string tag = xml.substr(i + 1, end - i - 1);
        if (tag.empty() || tag[0] == '?' || tag[0] == '!')
        {
            continue;
        }
        const std::string name = tag.substr(tag[0] == '/' ? 1 : 0, tag.find_first_of(" /", 1) - (tag[0] == '/' ? 1 : 0));
        if (tag[0] == '/')
        {
            if (open.empty() || open.back() != name)
            {
                return false;
            }
            open.pop_back();
        }
        else if (tag.back() != '/')
        {
            open.push_back(name);
        }
    }
    return open.empty();
}

} // namespace

TEST(snapshot, roundTripIsBitwise)
{
    const TemporaryFolder tmp;
    const Particles p = randomParticles(1001, 7);
    const std::string path = snapshotPath(tmp.path(), 0.125);
    EXPECT_EQ(path, tmp / "0.125.h5");
    writeSnapshot(path, p, 0.125, 3.5e-4, 4242);
    const Snapshot s = readSnapshot(path);
    expectIdentical(p, s.particles);
    EXPECT_EQ(s.time, 0.125);
    EXPECT_EQ(s.deltaT, 3.5e-4);
    EXPECT_EQ(s.step, 4242);
    EXPECT_EQ(filesIn(tmp.path()), (std::vector<std::string>{"0.125.h5"}));  // no .tmp left
    const SnapshotInfo info = readSnapshotInfo(path);
    EXPECT_EQ(info.count, 1001u);
    EXPECT_EQ(info.time, 0.125);
}

TEST(snapshot, emptyAndOverwrittenSnapshots)
{
    const TemporaryFolder tmp;
    const std::string path = snapshotPath(tmp.path(), 0);
    writeSnapshot(path, Particles(), 0, 0, 0);
    EXPECT_EQ(readSnapshot(path).particles.size(), 0u);
    const Particles p = randomParticles(10, 3);
    writeSnapshot(path, p, 0, 1e-3, 1);
    expectIdentical(p, readSnapshot(path).particles);
    EXPECT_EQ(filesIn(tmp.path()), (std::vector<std::string>{"0.h5"}));
}

TEST(snapshot, unreadableFilesAreNamed)
{
    const TemporaryFolder tmp;
    writeFile(tmp / "bad.h5", "not hdf5");
    EXPECT_EQ(errorOf([&] { readSnapshot(tmp / "bad.h5"); }),
              "snapshot '" + tmp / "bad.h5" + "': cannot open (not an HDF5 file?)");
    EXPECT_NE(errorOf([&] { readSnapshot(tmp / "none.h5"); }).find(tmp / "none.h5"), std::string::npos);
}

TEST(snapshot, listedByTime)
{
    const TemporaryFolder tmp;
    for (const double t : {0.5, 0.05, 1.0, 0.0})
    {
        writeSnapshot(snapshotPath(tmp.path(), t), randomParticles(4, 1), t, 1e-3, 0);
    }
    writeFile(tmp / "particles.xdmf", "");
    const std::vector<SnapshotInfo> list = listSnapshots(tmp.path());
    ASSERT_EQ(list.size(), 4u);
    EXPECT_EQ(list[0].time, 0.0);
    EXPECT_EQ(list[1].time, 0.05);
    EXPECT_EQ(list[3].path, tmp / "1.h5");
    EXPECT_TRUE(listSnapshots(tmp / "absent").empty());
}

TEST(xdmfIndex, namesEveryDatasetOfEverySnapshotAndIsWellFormed)
{
    const TemporaryFolder tmp;
    XdmfIndex index(tmp.path(), 0);
    for (const double t : {0.0, 0.05, 0.1})
    {
        const std::string path = snapshotPath(tmp.path(), t);
        writeSnapshot(path, randomParticles(12, 2), t, 1e-3, 0);
        index.add(SnapshotInfo{path, t, 12});
    }
    EXPECT_EQ(filesIn(tmp.path()), (std::vector<std::string>{"0.05.h5", "0.1.h5", "0.h5", "particles.xdmf"}));
    const std::string xml = readFile(index.path());
    EXPECT_TRUE(tagsBalance(xml)) << xml;
    EXPECT_NE(xml.find("<Xdmf Version=\"3.0\">"), std::string::npos);
    EXPECT_NE(xml.find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_NE(xml.find("<Time Value=\"0.05\"/>"), std::string::npos);
    EXPECT_NE(xml.find("TopologyType=\"Polyvertex\" NumberOfElements=\"12\""), std::string::npos);
    for (const char* file : {"0.h5", "0.05.h5", "0.1.h5"})
    {
        for (const SnapshotDataset& set : snapshotDatasets())
        {
            const std::string ref = std::string(">") + file + ":/" + set.name + "<";
            EXPECT_NE(xml.find(ref), std::string::npos) << ref;
        }
    }
    EXPECT_NE(xml.find("Dimensions=\"12 3\""), std::string::npos);

    // a real XML parser agrees, where Debian's python3 is there to ask
    if (std::filesystem::exists("/usr/bin/python3"))
    {
        const std::string command =
            "/usr/bin/python3 -c \"import sys, xml.etree.ElementTree as E; "
            "r = E.parse(sys.argv[1]).getroot(); "
            "sys.exit(0 if len(r.findall('./Domain/Grid/Grid')) == 3 else 1)\" '" + index.path() + "'";
        EXPECT_EQ(std::system(command.c_str()), 0);
    }
}

TEST(xdmfIndex, keepsEarlierSnapshotsOfTheFolderOnly)
{
    const TemporaryFolder tmp;
    for (const double t : {0.0, 0.5, 1.0})
    {
        writeSnapshot(snapshotPath(tmp.path(), t), randomParticles(3, 1), t, 1e-3, 0);
    }
    XdmfIndex index(tmp.path(), 0.5);
    ASSERT_EQ(index.snapshots().size(), 2u);
    EXPECT_EQ(index.snapshots()[1].time, 0.5);
    // a snapshot at a time already indexed replaces it
    index.add(SnapshotInfo{snapshotPath(tmp.path(), 0.5), 0.5, 3});
    index.add(SnapshotInfo{snapshotPath(tmp.path(), 0.75), 0.75, 3});
    ASSERT_EQ(index.snapshots().size(), 3u);
    EXPECT_EQ(index.snapshots()[2].time, 0.75);
    const std::string xml = readFile(index.path());
    EXPECT_EQ(xml.find("1.h5:/"), std::string::npos);
    EXPECT_TRUE(tagsBalance(xml));
    EXPECT_FALSE(std::filesystem::exists(index.path() + ".tmp"));
}
