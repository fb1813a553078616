// Loading, saving and calibrating radiographs: round trips against known pixels and spacing,
// and the messages for bad files.
#include "engine/io/dicom_writer.h"
#include "engine/io/radiograph_calibration.h"
#include "engine/io/radiograph_error.h"
#include "engine/io/radiograph_loader.h"

#include <gdcmAttribute.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmWriter.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace spine::engine;

namespace {

fs::path tempDir() {
    const fs::path dir =
        fs::temp_directory_path() / ("spinelab_io_radiograph_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

/// A 16-bit test image with structure everywhere (no two rows alike) and a known spacing.
GrayImage testImage(double sx = 0.4e-3, double sy = 0.5e-3) {
    GrayImage im(67, 43);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> d(0, 65535);
    for (auto& p : im.pixels)
        p = static_cast<float>(d(rng));
    im.pixelSpacingX = sx;
    im.pixelSpacingY = sy;
    return im;
}

RadiographError::Reason reasonOf(const fs::path& p) {
    try {
        loadRadiograph(p);
    } catch (const RadiographError& e) {
        return e.reason();
    }
    ADD_FAILURE() << "no RadiographError for " << p;
    return RadiographError::Reason::InvalidInput;
}

std::string messageOf(const fs::path& p) {
    try {
        loadRadiograph(p);
    } catch (const RadiographError& e) {
        return e.what();
    }
    return {};
}

void truncate(const fs::path& p, double fraction) {
    std::ifstream in(p, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    bytes.resize(static_cast<std::size_t>(fraction * static_cast<double>(bytes.size())));
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

} // namespace

TEST(RadiographIo, Png16RoundTripKeepsPixelsAndSpacing) {
    const GrayImage im = testImage();
    const fs::path p = tempDir() / "round.png";
    saveRadiographPng16(im, p);
    // The file is a genuine 16-bit PNG (read back by OpenCV directly).
    const cv::Mat raw = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(raw.type(), CV_16UC1);
    EXPECT_EQ(raw.at<std::uint16_t>(5, 9), static_cast<std::uint16_t>(im.at(9, 5)));
    const Radiograph r = loadRadiograph(p);
    EXPECT_EQ(r.format, RadiographFormat::Png);
    ASSERT_EQ(r.image.width, im.width);
    ASSERT_EQ(r.image.height, im.height);
    EXPECT_EQ(r.image.pixels, im.pixels);
    EXPECT_NEAR(r.image.pixelSpacingX, 0.4e-3, 1e-9);
    EXPECT_NEAR(r.image.pixelSpacingY, 0.5e-3, 1e-9);
}

TEST(RadiographIo, DicomRoundTripKeepsPixelsAndSpacing) {
    const GrayImage im = testImage();
    const fs::path p = tempDir() / "round.dcm";
    writeDicomSecondaryCapture(im, p);
    // Independently of our reader: Pixel Spacing holds row spacing (Y) first, in mm.
    gdcm::Reader reader;
    reader.SetFileName(p.string().c_str());
    ASSERT_TRUE(reader.Read());
    gdcm::Attribute<0x0028, 0x0030> ps;
    ps.SetFromDataSet(reader.GetFile().GetDataSet());
    EXPECT_NEAR(ps.GetValue(0), 0.5, 1e-9);
    EXPECT_NEAR(ps.GetValue(1), 0.4, 1e-9);

    const Radiograph r = loadRadiograph(p);
    EXPECT_EQ(r.format, RadiographFormat::Dicom);
    EXPECT_EQ(r.spacingSource, SpacingSource::DicomPixelSpacing);
    ASSERT_EQ(r.image.width, im.width);
    ASSERT_EQ(r.image.height, im.height);
    EXPECT_EQ(r.image.pixels, im.pixels);
    EXPECT_NEAR(r.image.pixelSpacingX, 0.4e-3, 1e-12);
    EXPECT_NEAR(r.image.pixelSpacingY, 0.5e-3, 1e-12);

    // The same pixels from the PNG written of the same image.
    const fs::path png = tempDir() / "same.png";
    saveRadiographPng16(im, png);
    EXPECT_EQ(loadRadiograph(png).image.pixels, r.image.pixels);
}

TEST(RadiographIo, DicomMonochrome1AndRescaleAreUndoneOnLoading) {
    GrayImage im(20, 10);
    const double slope = 2.0, intercept = -1000.0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            im.at(x, y) = static_cast<float>(intercept + slope * (100 * y + 3 * x));
    im.pixelSpacingX = im.pixelSpacingY = 0.15e-3;
    const fs::path p = tempDir() / "mono1.dcm";
    DicomWriteOptions o;
    o.monochrome1 = true;
    o.rescaleSlope = slope;
    o.rescaleIntercept = intercept;
    writeDicomSecondaryCapture(im, p, o);
    // Stored values are inverted raw values (checked with GDCM directly).
    gdcm::ImageReader ir;
    ir.SetFileName(p.string().c_str());
    ASSERT_TRUE(ir.Read());
    std::vector<char> buf(ir.GetImage().GetBufferLength());
    ASSERT_TRUE(ir.GetImage().GetBuffer(buf.data()));
    std::uint16_t stored;
    std::memcpy(&stored, buf.data() + 2 * (3 * 20 + 4), 2);
    EXPECT_EQ(stored, 65535 - (100 * 3 + 3 * 4));

    const Radiograph r = loadRadiograph(p);
    EXPECT_EQ(r.image.pixels, im.pixels); // bone bright again, in rescaled units
    bool inverted = false;
    for (const auto& n : r.notes)
        inverted = inverted || n.find("MONOCHROME1") != std::string::npos;
    EXPECT_TRUE(inverted);
}

TEST(RadiographIo, ImagerPixelSpacingIsCorrectedByTheMagnification) {
    GrayImage im = testImage(0.2e-3, 0.2e-3);
    const fs::path p = tempDir() / "imager.dcm";
    DicomWriteOptions o;
    o.imagerPixelSpacing = true;
    o.magnification = 1.25;
    writeDicomSecondaryCapture(im, p, o);
    const Radiograph r = loadRadiograph(p);
    EXPECT_EQ(r.spacingSource, SpacingSource::DicomImagerMagnified);
    EXPECT_NEAR(r.image.pixelSpacingX, 0.16e-3, 1e-12);
    EXPECT_NEAR(r.image.pixelSpacingY, 0.16e-3, 1e-12);
}

TEST(RadiographIo, UncalibratedImageWritesNoSpacing) {
    // A film without a known pixel size must not read back as calibrated (GDCM's image writer
    // would write its default 1\\1 mm Pixel Spacing).
    const fs::path p = tempDir() / "uncalibrated.dcm";
    writeDicomSecondaryCapture(testImage(0, 0), p);
    const Radiograph r = loadRadiograph(p);
    EXPECT_FALSE(r.image.isCalibrated());
    EXPECT_EQ(r.spacingSource, SpacingSource::None);
    EXPECT_EQ(r.image.width, 67);
}

TEST(RadiographIo, AbsurdSpacingIsDroppedOrRefused) {
    GrayImage im = testImage(50e-3, 50e-3); // 50 mm pixels
    const fs::path p = tempDir() / "absurd.dcm";
    writeDicomSecondaryCapture(im, p);
    const Radiograph r = loadRadiograph(p);
    EXPECT_FALSE(r.image.isCalibrated());
    EXPECT_EQ(r.spacingSource, SpacingSource::None);
    RadiographLoadOptions strict;
    strict.strictSpacing = true;
    try {
        loadRadiograph(p, strict);
        ADD_FAILURE() << "strict loading accepted 50 mm pixels";
    } catch (const RadiographError& e) {
        EXPECT_EQ(e.reason(), RadiographError::Reason::AbsurdSpacing);
        EXPECT_NE(std::string(e.what()).find("50 mm"), std::string::npos) << e.what();
    }
}

TEST(RadiographIo, CorruptAndTruncatedFilesGetClearMessages) {
    const fs::path dir = tempDir();
    // Missing.
    EXPECT_EQ(reasonOf(dir / "nothing_here.png"), RadiographError::Reason::MissingFile);
    EXPECT_NE(messageOf(dir / "nothing_here.png").find("does not exist"), std::string::npos);
    // A DICOM preamble followed by garbage.
    {
        std::ofstream out(dir / "corrupt.dcm", std::ios::binary);
        std::string bytes(128, '\0');
        bytes += "DICM";
        std::mt19937 rng(3);
        for (int i = 0; i < 400; ++i)
            bytes.push_back(static_cast<char>(rng() & 0xFF));
        out << bytes;
    }
    EXPECT_EQ(reasonOf(dir / "corrupt.dcm"), RadiographError::Reason::Unreadable);
    EXPECT_NE(messageOf(dir / "corrupt.dcm").find("not a readable DICOM file"), std::string::npos);
    // A truncated PNG.
    saveRadiographPng16(testImage(), dir / "truncated.png");
    truncate(dir / "truncated.png", 0.6);
    EXPECT_EQ(reasonOf(dir / "truncated.png"), RadiographError::Reason::Unreadable);
    EXPECT_NE(messageOf(dir / "truncated.png").find("corrupt or truncated"), std::string::npos);
    // A truncated DICOM (pixel data cut short).
    writeDicomSecondaryCapture(testImage(), dir / "truncated.dcm");
    truncate(dir / "truncated.dcm", 0.5);
    const auto reason = reasonOf(dir / "truncated.dcm");
    EXPECT_TRUE(reason == RadiographError::Reason::Unreadable ||
                reason == RadiographError::Reason::Unsupported);
    // Not an image at all.
    {
        std::ofstream out(dir / "notes.txt");
        out << "hello";
    }
    EXPECT_EQ(reasonOf(dir / "notes.txt"), RadiographError::Reason::Unreadable);
}

TEST(RadiographIo, DicomWithoutPixelDataIsRecognised) {
    const fs::path p = tempDir() / "nopixels.dcm";
    gdcm::Writer w;
    gdcm::DataSet& ds = w.GetFile().GetDataSet();
    gdcm::Attribute<0x0008, 0x0016> sop;
    sop.SetValue("1.2.840.10008.5.1.4.1.1.88.11"); // basic text SR
    ds.Replace(sop.GetAsDataElement());
    gdcm::Attribute<0x0008, 0x0018> inst;
    inst.SetValue("1.2.3.4.5.6.7");
    ds.Replace(inst.GetAsDataElement());
    gdcm::Attribute<0x0008, 0x0060> modality;
    modality.SetValue("SR");
    ds.Replace(modality.GetAsDataElement());
    w.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    w.SetFileName(p.string().c_str());
    ASSERT_TRUE(w.Write());
    EXPECT_EQ(reasonOf(p), RadiographError::Reason::NoPixelData);
    EXPECT_NE(messageOf(p).find("without pixel data"), std::string::npos);
}

TEST(RadiographIo, ColourTiffAndJpegLoadAsGrey) {
    const fs::path dir = tempDir();
    cv::Mat colour(30, 40, CV_8UC3, cv::Scalar(10, 100, 200)); // B, G, R
    ASSERT_TRUE(cv::imwrite((dir / "colour.png").string(), colour));
    const Radiograph c = loadRadiograph(dir / "colour.png");
    EXPECT_NEAR(c.image.at(3, 4), 0.299 * 200 + 0.587 * 100 + 0.114 * 10, 1.0);
    ASSERT_FALSE(c.notes.empty());
    EXPECT_NE(c.notes.front().find("colour"), std::string::npos);

    cv::Mat grey16(30, 40, CV_16U);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x)
            grey16.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(1000 * y + 7 * x);
    ASSERT_TRUE(cv::imwrite((dir / "grey.tif").string(), grey16));
    const Radiograph t = loadRadiograph(dir / "grey.tif");
    EXPECT_EQ(t.format, RadiographFormat::Tiff);
    EXPECT_EQ(t.image.at(11, 17), 1000.0f * 17 + 7.0f * 11);

    cv::Mat grey8(30, 40, CV_8U, cv::Scalar(120));
    ASSERT_TRUE(cv::imwrite((dir / "grey.jpg").string(), grey8));
    const Radiograph j = loadRadiograph(dir / "grey.jpg");
    EXPECT_EQ(j.format, RadiographFormat::Jpeg);
    EXPECT_NEAR(j.image.at(20, 10), 120.0, 2.0);
    EXPECT_FALSE(j.image.isCalibrated());
}

TEST(RadiographCalibration, MarkerOfKnownLengthGivesTheSpacing) {
    // A 300 x 400 pixel displacement is 500 pixels; 125 mm over it is 0.25 mm per pixel.
    CalibrationMarker m{{10, 20}, {310, 420}, 0.125};
    const Eigen::Vector2d s = spacingFromMarker(m);
    EXPECT_NEAR(s.x(), 0.25e-3, 1e-12);
    EXPECT_NEAR(s.y(), 0.25e-3, 1e-12);
    // Non-square pixels (Y twice X): 300 px along X at sx and 400 px along Y at 2 sx.
    const Eigen::Vector2d a = spacingFromMarker(m, 2.0);
    EXPECT_NEAR(std::hypot(300 * a.x(), 400 * a.y()), 0.125, 1e-12);
    EXPECT_NEAR(a.y() / a.x(), 2.0, 1e-12);

    Radiograph r;
    r.image = GrayImage(500, 500);
    calibrateFromMarker(r, m);
    EXPECT_EQ(r.spacingSource, SpacingSource::Marker);
    EXPECT_NEAR(r.image.pixelSpacingX, 0.25e-3, 1e-12);

    EXPECT_THROW(spacingFromMarker({{0, 0}, {2, 0}, 0.01}), RadiographError);  // too short
    EXPECT_THROW(spacingFromMarker({{0, 0}, {200, 0}, 0.0}), RadiographError); // no length
    try {
        spacingFromMarker({{0, 0}, {10, 0}, 1.0}); // 100 mm pixels
        ADD_FAILURE();
    } catch (const RadiographError& e) {
        EXPECT_EQ(e.reason(), RadiographError::Reason::AbsurdSpacing);
    }
}
