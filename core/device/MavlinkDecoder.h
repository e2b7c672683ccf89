#pragma once

#include "device/Mavlink.h"
#include "device/Protocol.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace magbench {

/// Decodes a MAVLink stream (Protocol::Mavlink): the chosen magnetometer message (MavlinkSource)
/// becomes samples, HEARTBEAT, PARAM_VALUE, COMMAND_ACK and STATUSTEXT become events
/// (DeviceEvent::Kind::Mavlink, with the frame's id, sender and payload, and a summary in
/// `text`), every other frame that passes its CRC is counted and passed over (a vehicle's
/// ATTITUDE, GPS_RAW_INT … are not rejects). Rejected, by reason: "bad CRC", "unknown message
/// id", "bytes between frames".
///
/// A sample's raw is the message's magnetometer numbers as sent (mgauss for SCALED_IMU, gauss for
/// HIGHRES_IMU, the sensor's units for RAW_IMU), its nt the same in nT. An autopilot applies its
/// own calibration before it sends SCALED_IMU; setCorrection() says how to take it off again, so
/// that `nt` is the sensor's own field. With source.holdUntilCorrected, samples are held back
/// (counted in held(), not kept) until setCorrection() or release() is called, never mixed.
///
/// How rejects are counted, the same however the stream is cut: each frame dropped for its CRC
/// or its id is one "bad CRC" or "unknown message id"; each run of other bytes that begins after
/// a good frame (or at the start) is one "bytes between frames"; the bytes are every byte not in
/// a good frame. A magnetometer reading that is not finite (HIGHRES_IMU floats, or after the
/// correction) is rejected as "not finite". A HIGHRES_IMU whose fields_updated is filled in but
/// has none of the magnetometer bits (6–8) is a repeat, passed over like other traffic.
class MavlinkDecoder : public Decoder
{
public:
    explicit MavlinkDecoder(const MavlinkSource& source = {});

    Protocol protocol() const override { return Protocol::Mavlink; }
    void feed(QByteArrayView bytes, std::vector<DecodedSample>& samples,
              std::vector<DeviceEvent>& events) override;

    const MavlinkSource& source() const { return m_source; }

    /// Every magnetometer message seen, selected or not: which, from whom, how many, the last.
    struct ImuSeen
    {
        std::uint32_t messageId = 0;
        std::uint8_t systemId = 0, componentId = 0;
        long long count = 0;
        Eigen::Vector3d lastNt = Eigen::Vector3d::Zero(); ///< as sent, in nT
    };
    const std::vector<ImuSeen>& imuSeen() const { return m_seen; }
    /// The first vehicle's last HEARTBEAT (not a GCS's), if any.
    const std::optional<mavlink::Heartbeat>& vehicleHeartbeat() const { return m_heartbeat; }
    std::uint8_t vehicleSystemId() const { return m_vehicleSystem; }
    std::uint8_t vehicleComponentId() const { return m_vehicleComponent; }
    /// Frames that passed their CRC and were passed over (other messages, other vehicles).
    long long ignoredFrames() const { return m_ignored; }
    /// Samples held back while the correction is not known.
    long long held() const { return m_held; }

    /// From now on a sample's nt = m · (nt as sent) + b: the autopilot's calibration undone.
    void setCorrection(const Eigen::Matrix3d& m, const Eigen::Vector3d& b);
    /// From now on samples go out as sent (nothing to undo, or it could not be known).
    void release();
    /// True while samples go out: from the start without source.holdUntilCorrected, otherwise
    /// once setCorrection() or release() was called.
    bool released() const { return m_released; }
    /// The system whose magnetometer frames are the samples: source.systemId, or the first
    /// sender of source.messageId heard (0 until then).
    std::uint8_t sampleSystemId() const { return m_sampleSystem; }

private:
    void handle(const mavlink::Frame& frame, int wireSize, std::vector<DecodedSample>& samples,
                std::vector<DeviceEvent>& events);
    void magnetometer(const mavlink::Frame& frame, int wireSize,
                      std::vector<DecodedSample>& samples);
    void noteHeartbeat(const mavlink::Frame& frame, const mavlink::Heartbeat& heartbeat);

    MavlinkSource m_source;
    mavlink::Parser m_parser;
    std::vector<mavlink::Frame> m_frames;
    std::vector<ImuSeen> m_seen;
    std::optional<mavlink::Heartbeat> m_heartbeat;
    std::uint8_t m_vehicleSystem = 0, m_vehicleComponent = 0;
    long long m_ignored = 0, m_held = 0;
    long long m_badCrcSeen = 0, m_unknownSeen = 0, m_skippedSeen = 0;
    long long m_noiseRunsSeen = 0;
    std::uint8_t m_sampleSystem = 0;
    bool m_released = false;
    Eigen::Matrix3d m_m = Eigen::Matrix3d::Identity();
    Eigen::Vector3d m_b = Eigen::Vector3d::Zero();
};

} // namespace magbench
