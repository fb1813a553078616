#include "engine/io/dicom_writer.h"

#include "engine/document/units.h"
#include "engine/io/radiograph_error.h"

#include <gdcmAttribute.h>
#include <gdcmImage.h>
#include <gdcmImageWriter.h>
#include <gdcmMediaStorage.h>
#include <gdcmReader.h>
#include <gdcmUIDGenerator.h>
#include <gdcmWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace spine::engine {

namespace {

template <std::uint16_t G, std::uint16_t E>
void setString(gdcm::DataSet& ds, const std::string& value, gdcm::VR vr) {
    gdcm::DataElement de(gdcm::Tag(G, E));
    std::string v = value;
    if (v.size() % 2 == 1)
        v += (vr == gdcm::VR::UI) ? '\0' : ' ';
    de.SetVR(vr);
    de.SetByteValue(v.data(), static_cast<std::uint32_t>(v.size()));
    ds.Replace(de);
}

} // namespace

void writeDicomSecondaryCapture(const GrayImage& image, const std::filesystem::path& path,
                                const DicomWriteOptions& options) {
    using Reason = RadiographError::Reason;
    if (image.empty() || image.pixels.size() != static_cast<std::size_t>(image.width) *
                                                    static_cast<std::size_t>(image.height))
        throw RadiographError(Reason::InvalidInput, "cannot write an empty or inconsistent image");
    if (!(options.rescaleSlope > 0) || !std::isfinite(options.rescaleSlope))
        throw RadiographError(Reason::InvalidInput, "DICOM rescale slope must be positive");

    std::vector<std::uint16_t> raw(image.pixels.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        double v = (image.pixels[i] - options.rescaleIntercept) / options.rescaleSlope;
        v = std::clamp(std::round(v), 0.0, 65535.0);
        if (options.monochrome1)
            v = 65535.0 - v;
        raw[i] = static_cast<std::uint16_t>(v);
    }

    gdcm::ImageWriter writer;
    gdcm::Image& im = writer.GetImage();
    im.SetNumberOfDimensions(2);
    im.SetDimension(0, static_cast<unsigned int>(image.width));
    im.SetDimension(1, static_cast<unsigned int>(image.height));
    im.SetPixelFormat(gdcm::PixelFormat(gdcm::PixelFormat::UINT16));
    im.SetPhotometricInterpretation(options.monochrome1
                                        ? gdcm::PhotometricInterpretation::MONOCHROME1
                                        : gdcm::PhotometricInterpretation::MONOCHROME2);
    im.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    if (image.isCalibrated() && !options.imagerPixelSpacing) {
        im.SetSpacing(0, image.pixelSpacingX * kMmPerM);
        im.SetSpacing(1, image.pixelSpacingY * kMmPerM);
    }
    im.SetSlope(options.rescaleSlope);
    im.SetIntercept(options.rescaleIntercept);

    gdcm::DataElement pixels(gdcm::Tag(0x7fe0, 0x0010));
    pixels.SetByteValue(reinterpret_cast<const char*>(raw.data()),
                        static_cast<std::uint32_t>(raw.size() * sizeof(std::uint16_t)));
    im.SetDataElement(pixels);

    gdcm::File& file = writer.GetFile();
    gdcm::DataSet& ds = file.GetDataSet();
    const gdcm::MediaStorage ms(gdcm::MediaStorage::SecondaryCaptureImageStorage);
    setString<0x0008, 0x0016>(ds, ms.GetString(), gdcm::VR::UI);
    gdcm::UIDGenerator uid;
    setString<0x0008, 0x0018>(ds, uid.Generate(), gdcm::VR::UI);
    setString<0x0008, 0x0060>(ds, "OT", gdcm::VR::CS);
    setString<0x0008, 0x0064>(ds, "WSD", gdcm::VR::CS); // conversion type: workstation
    setString<0x0010, 0x0010>(ds, "SpineLab^Synthetic", gdcm::VR::PN);
    if (image.isCalibrated()) {
        if (options.imagerPixelSpacing) {
            gdcm::Attribute<0x0018, 0x1164> a;
            a.SetValue(image.pixelSpacingY * kMmPerM, 0);
            a.SetValue(image.pixelSpacingX * kMmPerM, 1);
            ds.Replace(a.GetAsDataElement());
        } else {
            gdcm::Attribute<0x0028, 0x0030> a;
            a.SetValue(image.pixelSpacingY * kMmPerM, 0);
            a.SetValue(image.pixelSpacingX * kMmPerM, 1);
            ds.Replace(a.GetAsDataElement());
        }
        if (options.magnification > 0) {
            gdcm::Attribute<0x0018, 0x1114> m;
            m.SetValue(options.magnification);
            ds.Replace(m.GetAsDataElement());
        }
    }
    if (options.rescaleSlope != 1.0 || options.rescaleIntercept != 0.0) {
        gdcm::Attribute<0x0028, 0x1053> s;
        s.SetValue(options.rescaleSlope);
        ds.Replace(s.GetAsDataElement());
        gdcm::Attribute<0x0028, 0x1052> i;
        i.SetValue(options.rescaleIntercept);
        ds.Replace(i.GetAsDataElement());
    }
    writer.SetFileName(path.string().c_str());
    if (!writer.Write())
        throw RadiographError(Reason::WriteFailed,
                              "cannot write DICOM file '" + path.string() + "'");
    if (!image.isCalibrated() || options.imagerPixelSpacing) {
        // GDCM's image writer always writes a spacing (for a secondary capture the Nominal Scanned
        // Pixel Spacing, 1\1 mm when none is set): remove it, so that a film of unknown pixel size
        // does not read back as calibrated, nor the detector's spacing as the calibrated one.
        gdcm::Reader reader;
        reader.SetFileName(path.string().c_str());
        if (!reader.Read())
            throw RadiographError(Reason::WriteFailed,
                                  "cannot read back DICOM file '" + path.string() + "'");
        reader.GetFile().GetDataSet().Remove(gdcm::Tag(0x0028, 0x0030));
        reader.GetFile().GetDataSet().Remove(gdcm::Tag(0x0018, 0x2010));
        gdcm::Writer plain;
        plain.SetFile(reader.GetFile());
        plain.SetFileName(path.string().c_str());
        if (!plain.Write())
            throw RadiographError(Reason::WriteFailed,
                                  "cannot write DICOM file '" + path.string() + "'");
    }
}

} // namespace spine::engine
