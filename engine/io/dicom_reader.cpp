#include "engine/io/dicom_reader.h"

#include "engine/document/units.h"
#include "engine/io/radiograph_calibration.h"
#include "engine/io/radiograph_error.h"

#include <gdcmAttribute.h>
#include <gdcmImage.h>
#include <gdcmImageApplyLookupTable.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmTrace.h>
#include <gdcmTransferSyntax.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

namespace spine::engine {

namespace {

using Reason = RadiographError::Reason;

bool hasValue(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
    return ds.FindDataElement(tag) && !ds.GetDataElement(tag).IsEmpty();
}

/// A two-valued decimal string (row spacing \ column spacing, mm) as (x, y) in metres.
template <std::uint16_t G, std::uint16_t E>
std::optional<std::pair<double, double>> spacingAttribute(const gdcm::DataSet& ds) {
    if (!hasValue(ds, gdcm::Tag(G, E)))
        return std::nullopt;
    gdcm::Attribute<G, E> a;
    a.SetFromDataSet(ds);
    if (a.GetNumberOfValues() < 2)
        return std::nullopt;
    const double rowMm = a.GetValue(0);
    const double colMm = a.GetValue(1);
    return std::make_pair(colMm * kMPerMm, rowMm * kMPerMm);
}

template <std::uint16_t G, std::uint16_t E>
std::optional<double> decimalAttribute(const gdcm::DataSet& ds) {
    if (!hasValue(ds, gdcm::Tag(G, E)))
        return std::nullopt;
    gdcm::Attribute<G, E> a;
    a.SetFromDataSet(ds);
    const double v = a.GetValue();
    if (!std::isfinite(v))
        return std::nullopt;
    return v;
}

std::string mm(double metres) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.4g mm", metres * kMmPerM);
    return buf;
}

/// Raw sample i (of `count` per pixel) at pixel p, with the bits-stored mask / sign extension.
double rawSample(const std::vector<char>& buffer, const gdcm::PixelFormat& pf, std::size_t index) {
    const unsigned bitsAllocated = pf.GetBitsAllocated();
    const unsigned bitsStored = pf.GetBitsStored();
    const bool isSigned = pf.GetPixelRepresentation() == 1;
    std::int64_t v = 0;
    if (pf.GetScalarType() == gdcm::PixelFormat::FLOAT32) {
        float f;
        std::memcpy(&f, buffer.data() + 4 * index, 4);
        return f;
    }
    if (pf.GetScalarType() == gdcm::PixelFormat::FLOAT64) {
        double d;
        std::memcpy(&d, buffer.data() + 8 * index, 8);
        return d;
    }
    switch (bitsAllocated) {
    case 8: {
        std::uint8_t u;
        std::memcpy(&u, buffer.data() + index, 1);
        v = u;
        break;
    }
    case 16: {
        std::uint16_t u;
        std::memcpy(&u, buffer.data() + 2 * index, 2);
        v = u;
        break;
    }
    case 32: {
        std::uint32_t u;
        std::memcpy(&u, buffer.data() + 4 * index, 4);
        v = u;
        break;
    }
    default:
        return 0.0;
    }
    if (bitsStored > 0 && bitsStored < 64) {
        const std::int64_t mask = (std::int64_t{1} << bitsStored) - 1;
        v &= mask;
        if (isSigned && (v & (std::int64_t{1} << (bitsStored - 1))))
            v -= std::int64_t{1} << bitsStored;
    }
    return static_cast<double>(v);
}

} // namespace

Radiograph readDicomRadiograph(const std::filesystem::path& path, bool strictSpacing) {
    // GDCM reports to stderr; our exceptions say what went wrong.
    gdcm::Trace::WarningOff();
    gdcm::Trace::ErrorOff();
    gdcm::Trace::DebugOff();
    // First the data set alone, to tell "not DICOM" from "DICOM without an image".
    gdcm::Reader reader;
    reader.SetFileName(path.string().c_str());
    if (!reader.Read())
        throw RadiographError(
            Reason::Unreadable,
            quotedPath(path) + " is not a readable DICOM file (corrupt, truncated or not DICOM)");
    const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
    if (!ds.FindDataElement(gdcm::Tag(0x7fe0, 0x0010)))
        throw RadiographError(Reason::NoPixelData,
                              quotedPath(path) +
                                  " is a DICOM object without pixel data (not an image)");

    gdcm::ImageReader imageReader;
    imageReader.SetFileName(path.string().c_str());
    if (!imageReader.Read())
        throw RadiographError(Reason::Unreadable,
                              quotedPath(path) + " holds DICOM pixel data GDCM cannot interpret");
    gdcm::Image image = imageReader.GetImage();
    const std::string syntax =
        image.GetTransferSyntax().GetString() ? image.GetTransferSyntax().GetString() : "unknown";

    Radiograph r;
    r.path = path.string();
    r.format = RadiographFormat::Dicom;

    if (image.GetPhotometricInterpretation() == gdcm::PhotometricInterpretation::PALETTE_COLOR) {
        gdcm::ImageApplyLookupTable lut;
        lut.SetInput(image);
        if (!lut.Apply())
            throw RadiographError(Reason::Unsupported,
                                  quotedPath(path) +
                                      ": its palette colour lookup table cannot be applied");
        image = lut.GetOutput();
        r.notes.push_back("palette colour image: lookup table applied");
    }

    const unsigned int nDims = image.GetNumberOfDimensions();
    const unsigned int* dims = image.GetDimensions();
    const int width = static_cast<int>(dims[0]);
    const int height = static_cast<int>(dims[1]);
    if (width <= 0 || height <= 0)
        throw RadiographError(Reason::NoPixelData, quotedPath(path) + " has an empty image");
    if (nDims > 2 && dims[2] > 1)
        r.notes.push_back("multi-frame image (" + std::to_string(dims[2]) +
                          " frames): the first frame is used");

    // GDCM accepts uncompressed pixel data cut short ("use at own risk", zero-filled): refuse
    // it, counting the bytes the file really holds after the (little-endian) pixel data header.
    if (!image.GetTransferSyntax().IsEncapsulated() &&
        image.GetTransferSyntax() != gdcm::TransferSyntax::ExplicitVRBigEndian) {
        std::ifstream in(path, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                      std::istreambuf_iterator<char>());
        const char tag[4] = {'\xE0', '\x7F', '\x10', '\x00'};
        const auto it = std::find_end(bytes.begin(), bytes.end(), tag, tag + 4);
        unsigned long stored = 0;
        if (it != bytes.end()) {
            const std::size_t pos = static_cast<std::size_t>(it - bytes.begin());
            const bool explicitVr =
                pos + 6 <= bytes.size() &&
                ((bytes[pos + 4] == 'O' && (bytes[pos + 5] == 'W' || bytes[pos + 5] == 'B')));
            const std::size_t start = pos + (explicitVr ? 12u : 8u);
            stored = start <= bytes.size() ? bytes.size() - start : 0u;
        }
        if (stored < image.GetBufferLength())
            throw RadiographError(Reason::Unreadable,
                                  quotedPath(path) + " is truncated: its pixel data holds " +
                                      std::to_string(stored) + " of " +
                                      std::to_string(image.GetBufferLength()) + " bytes");
    }
    std::vector<char> buffer(image.GetBufferLength());
    if (buffer.empty() || !image.GetBuffer(buffer.data()))
        throw RadiographError(Reason::Unsupported,
                              quotedPath(path) + ": pixel data in transfer syntax '" + syntax +
                                  "' cannot be decoded by this build (GDCM)");

    const gdcm::PixelFormat pf = image.GetPixelFormat();
    const unsigned spp = pf.GetSamplesPerPixel();
    const std::size_t bytesPerSample = (pf.GetBitsAllocated() + 7u) / 8u;
    const std::size_t nPixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (pf.GetBitsAllocated() == 1 || buffer.size() < nPixels * spp * bytesPerSample)
        throw RadiographError(Reason::Unsupported, quotedPath(path) + ": " +
                                                       std::to_string(pf.GetBitsAllocated()) +
                                                       "-bit pixel data is not supported");
    r.bitsStored = pf.GetBitsStored();

    const gdcm::PhotometricInterpretation pi = image.GetPhotometricInterpretation();
    const bool monochrome1 = pi == gdcm::PhotometricInterpretation::MONOCHROME1;
    const double slope = decimalAttribute<0x0028, 0x1053>(ds).value_or(1.0);
    const double intercept = decimalAttribute<0x0028, 0x1052>(ds).value_or(0.0);
    const bool rescale = slope != 1.0 || intercept != 0.0;
    const bool planar = image.GetPlanarConfiguration() == 1;

    double rawMin = 0, rawMax = 0;
    if (pf.GetPixelRepresentation() == 1) {
        rawMin = -std::ldexp(1.0, static_cast<int>(pf.GetBitsStored()) - 1);
        rawMax = -rawMin - 1;
    } else {
        rawMax = std::ldexp(1.0, static_cast<int>(pf.GetBitsStored())) - 1;
    }

    r.image = GrayImage(width, height);
    const bool ybr = pi == gdcm::PhotometricInterpretation::YBR_FULL ||
                     pi == gdcm::PhotometricInterpretation::YBR_FULL_422 ||
                     pi == gdcm::PhotometricInterpretation::YBR_PARTIAL_422 ||
                     pi == gdcm::PhotometricInterpretation::YBR_PARTIAL_420 ||
                     pi == gdcm::PhotometricInterpretation::YBR_ICT ||
                     pi == gdcm::PhotometricInterpretation::YBR_RCT;
    for (std::size_t p = 0; p < nPixels; ++p) {
        double raw = 0;
        if (spp == 1) {
            raw = rawSample(buffer, pf, p);
        } else {
            auto sample = [&](std::size_t c) {
                return rawSample(buffer, pf, planar ? c * nPixels + p : p * spp + c);
            };
            raw = ybr ? sample(0) : 0.299 * sample(0) + 0.587 * sample(1) + 0.114 * sample(2);
        }
        if (monochrome1)
            raw = rawMax + rawMin - raw;
        r.image.pixels[p] = static_cast<float>(slope * raw + intercept);
    }
    if (spp != 1)
        r.notes.push_back(std::string("colour DICOM image (") + pi.GetString() +
                          ") converted to grey");
    if (monochrome1)
        r.notes.push_back("MONOCHROME1 image inverted so that bone is bright");
    if (rescale)
        r.notes.push_back("rescale slope " + std::to_string(slope) + " and intercept " +
                          std::to_string(intercept) + " applied");

    // Spacing: calibrated Pixel Spacing first, then the detector's, then a digitiser's.
    std::optional<std::pair<double, double>> spacing;
    if ((spacing = spacingAttribute<0x0028, 0x0030>(ds))) {
        r.spacingSource = SpacingSource::DicomPixelSpacing;
    } else if ((spacing = spacingAttribute<0x0018, 0x1164>(ds))) {
        r.spacingSource = SpacingSource::DicomImagerSpacing;
        if (auto mag = decimalAttribute<0x0018, 0x1114>(ds); mag && *mag > 0.5 && *mag < 5) {
            spacing->first /= *mag;
            spacing->second /= *mag;
            r.spacingSource = SpacingSource::DicomImagerMagnified;
            r.notes.push_back("Imager Pixel Spacing divided by the estimated radiographic "
                              "magnification factor " +
                              std::to_string(*mag));
        } else {
            r.notes.push_back("spacing is the detector's (Imager Pixel Spacing): lengths in the "
                              "patient are smaller by the magnification; calibrate with a marker "
                              "in the patient plane for true sizes");
        }
    } else if ((spacing = spacingAttribute<0x0018, 0x2010>(ds))) {
        r.spacingSource = SpacingSource::DicomNominalScanned;
        r.notes.push_back("spacing is the digitiser's (Nominal Scanned Pixel Spacing)");
    }
    if (spacing) {
        if (isPlausiblePixelSpacing(spacing->first, spacing->second)) {
            r.image.pixelSpacingX = spacing->first;
            r.image.pixelSpacingY = spacing->second;
        } else {
            if (strictSpacing)
                requirePlausiblePixelSpacing(spacing->first, spacing->second, quotedPath(path));
            r.notes.push_back("implausible pixel spacing " + mm(spacing->first) + " x " +
                              mm(spacing->second) +
                              " in the file ignored: calibrate with a marker");
            r.spacingSource = SpacingSource::None;
        }
    } else {
        r.notes.push_back("no pixel spacing in the file: calibrate with a marker of known length");
    }
    return r;
}

} // namespace spine::engine
