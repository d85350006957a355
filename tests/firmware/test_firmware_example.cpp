// The example firmware (resources/firmware/example) on a simulated board of ICM-20948s: its
// register set-up, and its stream decoded by FlexNav's own decoder, bit for bit.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/raw_counts.h"
#include "flexnav_example.h"
#include "icm20948.h"
#include "icm20948_registers.h"
#include "io/protocol/frame_decoder.h"
#include "simulated_board.h"

namespace flexnav {
namespace {

// Runs `ticks` ticks of the set-up `fw` on `board`, as main() does; the frames FlexNav decodes from its UART.
std::vector<DecodedFrame> streamed(SimulatedBoard& board, flexnav_example& fw, int ticks) {
  board.allowTicks(ticks);
  flexnav_example_run(&fw);
  FrameDecoder decoder(board.chips.size());
  std::vector<DecodedFrame> frames = decoder.push(board.uart.data(), board.uart.size());
  EXPECT_EQ(decoder.stats().crc_errors, 0u);
  EXPECT_EQ(decoder.stats().bytes_skipped, 0u);
  EXPECT_EQ(decoder.stats().dropped_frames, 0u);
  return frames;
}

// The decoded counts of `frames` are the chips' (wireCountsOf), except the axes `zeroed` says.
void expectCountsOf(const std::vector<DecodedFrame>& frames, const SimulatedBoard& board,
                    const std::vector<int>& zeroed_axes = {}) {
  for (std::size_t k = 0; k < frames.size(); ++k)
    for (std::size_t s = 0; s < board.chips.size(); ++s) {
      const auto expected = wireCountsOf(board.counts(static_cast<int>(k), static_cast<int>(s)));
      const int zeroed = s < zeroed_axes.size() ? zeroed_axes[s] : 0;  // the last `zeroed` axes are 0
      for (int a = 0; a < 9; ++a)
        ASSERT_EQ(frames[k].sensors[s][a], a >= 9 - zeroed ? 0 : expected[a]) << "frame " << k << " sensor " << s << " axis " << a;
    }
}

int setUp(flexnav_example& fw, std::size_t sensors, uint16_t rate_hz = 200) {
  flexnav_example_config config = flexnav_example_default_config(static_cast<uint8_t>(sensors));
  config.rate_hz = rate_hz;
  return flexnav_example_setup(&fw, &config);
}

TEST(FirmwareExample, SetsUpEverySensorForTheRawScaleFlexNavAssumes) {
  SimulatedBoard board(4);
  flexnav_example fw;
  ASSERT_EQ(setUp(fw, 4), FLEXNAV_EXAMPLE_OK);
  EXPECT_EQ(fw.failed, 0);
  EXPECT_EQ(fw.period_us, 5000u);
  // core/common/raw_counts.h: +-2 g at 16384 counts per g (ACCEL_FS_SEL 0), +-500 dps at 65.5 per dps (GYRO_FS_SEL 1).
  EXPECT_DOUBLE_EQ(kIcm20948AccelLsb_mps2 * (16384 >> fw.config.accel_fs_sel), kStandardGravity_mps2);
  EXPECT_DOUBLE_EQ(kIcm20948GyroLsb_radps * (131.0 / (1 << fw.config.gyro_fs_sel)), kDegToRad);
  for (const SimulatedIcm20948& chip : board.chips) {
    EXPECT_EQ(chip.bank(), 0);  // the tick's burst reads bank 0
    EXPECT_EQ(chip.registerAt(0, ICM20948_PWR_MGMT_1), ICM20948_PWR_MGMT_1_CLKSEL_AUTO);  // awake
    EXPECT_EQ(chip.registerAt(0, ICM20948_USER_CTRL), ICM20948_USER_CTRL_I2C_MST_EN | ICM20948_USER_CTRL_I2C_IF_DIS);
    EXPECT_EQ(chip.registerAt(2, ICM20948_GYRO_SMPLRT_DIV), 4);  // 1100 / 5 = 220 Hz
    EXPECT_EQ(chip.registerAt(2, ICM20948_ACCEL_SMPLRT_DIV_1), 0);
    EXPECT_EQ(chip.registerAt(2, ICM20948_ACCEL_SMPLRT_DIV_2), 4);  // 1125 / 5 = 225 Hz
    EXPECT_EQ(chip.registerAt(2, ICM20948_GYRO_CONFIG_1), (3 << 3) | (1 << 1) | 1);  // 51 Hz low-pass, +-500 dps
    EXPECT_EQ(chip.registerAt(2, ICM20948_ACCEL_CONFIG), (3 << 3) | (0 << 1) | 1);   // 50 Hz low-pass, +-2 g
    EXPECT_EQ(chip.registerAt(2, ICM20948_ODR_ALIGN_EN), 1);
    EXPECT_EQ(chip.magnetometer().read(AK09916_CNTL2), AK09916_CNTL2_CONTINUOUS_100HZ);
    EXPECT_EQ(chip.registerAt(3, ICM20948_I2C_SLV0_ADDR), AK09916_I2C_ADDRESS | ICM20948_I2C_SLV_RNW);
    EXPECT_EQ(chip.registerAt(3, ICM20948_I2C_SLV0_REG), AK09916_HXL);
    EXPECT_EQ(chip.registerAt(3, ICM20948_I2C_SLV0_CTRL), ICM20948_I2C_SLV_EN | 8);
  }
  EXPECT_EQ(board.bad_chip_selects, 0);
  EXPECT_TRUE(board.uart.empty());  // nothing is sent before the ticks
}

TEST(FirmwareExample, FullScalesAndRateSetTheirRegisters) {
  SimulatedBoard board(1);
  flexnav_example fw;
  flexnav_example_config config = flexnav_example_default_config(1);
  config.rate_hz = 100;
  config.accel_fs_sel = 3;
  config.gyro_fs_sel = 2;
  ASSERT_EQ(flexnav_example_setup(&fw, &config), FLEXNAV_EXAMPLE_OK);
  EXPECT_EQ(fw.period_us, 10000u);
  EXPECT_EQ(board.chips[0].registerAt(2, ICM20948_GYRO_SMPLRT_DIV), 10);  // 100 Hz
  EXPECT_EQ(board.chips[0].registerAt(2, ICM20948_ACCEL_SMPLRT_DIV_2), 10);  // 102 Hz
  EXPECT_EQ(board.chips[0].registerAt(2, ICM20948_GYRO_CONFIG_1), (4 << 3) | (2 << 1) | 1);  // 24 Hz, +-1000 dps
  EXPECT_EQ(board.chips[0].registerAt(2, ICM20948_ACCEL_CONFIG), (4 << 3) | (3 << 1) | 1);   // 24 Hz, +-16 g
}

TEST(FirmwareExample, StreamsEverySensorsNineAxesBitForBitOneBurstReadEach) {
  SimulatedBoard board(32);
  // The int16 ends and the AK09916's, at the first tick; -32768 on its Y axis is held at 32767.
  board.counts = [](int tick, int chip) {
    if (tick == 0 && chip == 0) return ChipCounts{-32768, 32767, -1, 1, 256, -256, 32752, -32768, -32752};
    return sweptCounts(tick, chip);
  };
  flexnav_example fw;
  ASSERT_EQ(setUp(fw, 32), FLEXNAV_EXAMPLE_OK);
  const long setup_transactions = board.spi_transactions;
  const std::vector<DecodedFrame> frames = streamed(board, fw, 50);
  ASSERT_EQ(frames.size(), 50u);
  EXPECT_EQ(board.uart.size(), 50u * FLEXNAV_FRAME_BYTES(32));
  EXPECT_EQ(board.spi_transactions - setup_transactions, 50 * 32);
  EXPECT_EQ(frames[0].sensors[0][7], 32767);
  EXPECT_EQ(frames[0].sensors[0][8], 32752);
  expectCountsOf(frames, board);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].sequence, k);
    EXPECT_EQ(frames[k].timestamp_us, board.tick_start_us + (k + 1) * 5000u);  // at the tick, not after the reads
  }
}

TEST(FirmwareExample, StampsStepByThePeriodAcrossTheClocksWrap) {
  SimulatedBoard board(2);
  flexnav_example fw;
  ASSERT_EQ(setUp(fw, 2, 1000), FLEXNAV_EXAMPLE_OK);
  board.clock_us = 0xFFFFFFFFu - 4500u;  // wraps before the fifth tick
  const std::vector<DecodedFrame> frames = streamed(board, fw, 20);
  ASSERT_EQ(frames.size(), 20u);
  for (std::size_t k = 1; k < frames.size(); ++k) EXPECT_EQ(frames[k].timestamp_us - frames[k - 1].timestamp_us, 1000u) << k;
  EXPECT_EQ(frames[19].timestamp_us, 0xFFFFFFFFull - 4500u + 20 * 1000u);  // unwrapped past 2^32
}

TEST(FirmwareExample, SequenceWrapsAt65536WithoutALostFrame) {
  SimulatedBoard board(1);
  flexnav_example fw;
  ASSERT_EQ(setUp(fw, 1, 1000), FLEXNAV_EXAMPLE_OK);
  const std::vector<DecodedFrame> frames = streamed(board, fw, 65536 + 3);
  ASSERT_EQ(frames.size(), 65539u);
  EXPECT_EQ(frames[65535].sequence, 65535);
  EXPECT_EQ(frames[65536].sequence, 0);
  EXPECT_EQ(frames[65538].sequence, 2);
}

// Another part on chip select 2, or none (every byte 0xFF: counts of -1 if it were read).
void expectSensorTwoNotFound(const SimulatedIcm20948& in_its_place) {
  SimulatedBoard board(4);
  board.chips[2] = in_its_place;
  flexnav_example fw;
  ASSERT_EQ(setUp(fw, 4), FLEXNAV_EXAMPLE_SENSOR_FAILED);
  EXPECT_EQ(fw.failed, 1);
  EXPECT_EQ(fw.status[2], FLEXNAV_SENSOR_NOT_FOUND);
  EXPECT_EQ(fw.status[0] | fw.status[1] | fw.status[3], FLEXNAV_SENSOR_OK);
  const std::vector<DecodedFrame> frames = streamed(board, fw, 10);
  ASSERT_EQ(frames.size(), 10u);
  expectCountsOf(frames, board, {0, 0, 9, 0});
  EXPECT_EQ(board.chips[2].registerAt(0, ICM20948_PWR_MGMT_1) & ICM20948_PWR_MGMT_1_SLEEP, ICM20948_PWR_MGMT_1_SLEEP);  // left asleep
}

TEST(FirmwareExample, ASensorWhoseWhoAmIIsWrongStreamsAsZerosAndSetUpSaysWhich) {
  expectSensorTwoNotFound(SimulatedIcm20948(0x71));
  expectSensorTwoNotFound(SimulatedIcm20948::absent());
}

TEST(FirmwareExample, AMagnetometerThatDoesNotAnswerZeroesOnlyItsThreeAxes) {
  SimulatedBoard board(3);
  board.chips[1].magnetometer().answers = false;
  flexnav_example fw;
  ASSERT_EQ(setUp(fw, 3), FLEXNAV_EXAMPLE_SENSOR_FAILED);
  EXPECT_EQ(fw.failed, 1);
  EXPECT_EQ(fw.status[1], FLEXNAV_SENSOR_NO_MAGNETOMETER);
  EXPECT_EQ(board.chips[1].registerAt(3, ICM20948_I2C_SLV0_CTRL), 0);  // no read set up for a part that is not there
  const std::vector<DecodedFrame> frames = streamed(board, fw, 10);
  ASSERT_EQ(frames.size(), 10u);
  expectCountsOf(frames, board, {0, 3, 0});
}

TEST(FirmwareExample, RefusesSensorCountsRatesAndScalesItCannotServeWithoutTouchingTheBus) {
  SimulatedBoard board(FLEXNAV_MAX_SENSORS + 1);
  flexnav_example fw;
  const flexnav_example_config sound = flexnav_example_default_config(1);
  std::vector<flexnav_example_config> bad(7, sound);
  bad[0].sensors = 0;
  bad[1].sensors = FLEXNAV_MAX_SENSORS + 1;
  bad[2].rate_hz = 0;
  bad[3].rate_hz = ICM20948_RATE_MIN_HZ - 1;
  bad[4].rate_hz = ICM20948_RATE_MAX_HZ + 1;
  bad[5].accel_fs_sel = 4;
  bad[6].gyro_fs_sel = 4;
  for (std::size_t i = 0; i < bad.size(); ++i) {
    EXPECT_EQ(flexnav_example_setup(&fw, &bad[i]), FLEXNAV_EXAMPLE_BAD_CONFIG) << i;
    board.allowTicks(5);
    flexnav_example_run(&fw);
    EXPECT_EQ(flexnav_example_tick(&fw), 0u);
  }
  EXPECT_EQ(board.spi_transactions, 0);
  EXPECT_TRUE(board.uart.empty());
}

TEST(FirmwareExample, TakesFlexNavsMostSensors) {
  SimulatedBoard board(FLEXNAV_MAX_SENSORS);
  flexnav_example fw;
  ASSERT_EQ(setUp(fw, FLEXNAV_MAX_SENSORS), FLEXNAV_EXAMPLE_OK);
  const std::vector<DecodedFrame> frames = streamed(board, fw, 3);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(board.uart.size(), 3u * FLEXNAV_MAX_FRAME_BYTES);
  expectCountsOf(frames, board);
}

}  // namespace
}  // namespace flexnav
