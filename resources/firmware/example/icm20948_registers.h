/* The TDK InvenSense ICM-20948 register map (datasheet DS-000189, section "Register map") as far
 * as the example uses it, and the AK09916 magnetometer's behind its auxiliary I2C master.
 * Registers are 7-bit addresses in one of four user banks chosen by REG_BANK_SEL, which every
 * bank holds at 0x7F. Over SPI the first byte is the address with bit 7 set to read, clear to
 * write; the part then reads or writes consecutive addresses for as long as chip select stays low. */
#ifndef ICM20948_REGISTERS_H
#define ICM20948_REGISTERS_H

#define ICM20948_SPI_READ 0x80u
#define ICM20948_WHO_AM_I_VALUE 0xEAu

/* Every bank */
#define ICM20948_REG_BANK_SEL 0x7Fu /* USER_BANK in bits 5:4 */
#define ICM20948_BANK(n) ((unsigned)(n) << 4)

/* User bank 0 */
#define ICM20948_WHO_AM_I 0x00u
#define ICM20948_USER_CTRL 0x03u
#define ICM20948_USER_CTRL_I2C_MST_EN 0x20u  /* the auxiliary I2C master drives the AK09916 */
#define ICM20948_USER_CTRL_I2C_IF_DIS 0x10u  /* SPI only: the I2C slave interface off */
#define ICM20948_USER_CTRL_I2C_MST_RST 0x02u
#define ICM20948_PWR_MGMT_1 0x06u
#define ICM20948_PWR_MGMT_1_DEVICE_RESET 0x80u
#define ICM20948_PWR_MGMT_1_SLEEP 0x40u
#define ICM20948_PWR_MGMT_1_CLKSEL_AUTO 0x01u /* the gyro's PLL when ready, else the internal oscillator */
#define ICM20948_PWR_MGMT_2 0x07u             /* DISABLE_ACCEL 5:3, DISABLE_GYRO 2:0; 0: all axes on */
#define ICM20948_I2C_MST_STATUS 0x17u         /* cleared by reading it */
#define ICM20948_I2C_MST_STATUS_SLV4_DONE 0x40u
#define ICM20948_I2C_MST_STATUS_SLV4_NACK 0x10u
#define ICM20948_ACCEL_XOUT_H 0x2Du /* ACCEL_X/Y/Z, GYRO_X/Y/Z, TEMP: big-endian int16, 0x2D..0x3A */
#define ICM20948_GYRO_XOUT_H 0x33u
#define ICM20948_TEMP_OUT_H 0x39u
#define ICM20948_EXT_SLV_SENS_DATA_00 0x3Bu /* .._23 at 0x52: what I2C_SLV0..3 read, in order */

/* User bank 2 */
#define ICM20948_GYRO_SMPLRT_DIV 0x00u   /* gyro ODR = 1.1 kHz / (1 + GYRO_SMPLRT_DIV) */
#define ICM20948_GYRO_CONFIG_1 0x01u     /* GYRO_DLPFCFG 5:3, GYRO_FS_SEL 2:1, GYRO_FCHOICE 0 */
#define ICM20948_ODR_ALIGN_EN 0x09u      /* the ODRs of accel, gyro and I2C master start together */
#define ICM20948_ACCEL_SMPLRT_DIV_1 0x10u /* ACCEL_SMPLRT_DIV bits 11:8 */
#define ICM20948_ACCEL_SMPLRT_DIV_2 0x11u /* bits 7:0; accel ODR = 1.125 kHz / (1 + ACCEL_SMPLRT_DIV) */
#define ICM20948_ACCEL_CONFIG 0x14u      /* ACCEL_DLPFCFG 5:3, ACCEL_FS_SEL 2:1, ACCEL_FCHOICE 0 */
#define ICM20948_CONFIG_DLPFCFG(cfg) ((unsigned)(cfg) << 3)
#define ICM20948_CONFIG_FS_SEL(fs) ((unsigned)(fs) << 1)
#define ICM20948_CONFIG_FCHOICE 0x01u    /* the low-pass filter in the path */
#define ICM20948_GYRO_ODR_HZ 1100u
#define ICM20948_ACCEL_ODR_HZ 1125u

/* User bank 3: the auxiliary I2C master */
#define ICM20948_I2C_MST_CTRL 0x01u
#define ICM20948_I2C_MST_CTRL_P_NSR 0x10u   /* a stop between reads, not a restart */
#define ICM20948_I2C_MST_CLK_345_KHZ 0x07u  /* the datasheet's recommended I2C_MST_CLK */
#define ICM20948_I2C_SLV0_ADDR 0x03u        /* I2C_SLV0_RNW bit 7, I2C_ID_0 6:0 */
#define ICM20948_I2C_SLV0_REG 0x04u
#define ICM20948_I2C_SLV0_CTRL 0x05u        /* I2C_SLV0_EN bit 7, I2C_SLV0_LENG 3:0 */
#define ICM20948_I2C_SLV4_ADDR 0x13u        /* SLV4: one byte, on demand, done in I2C_MST_STATUS */
#define ICM20948_I2C_SLV4_REG 0x14u
#define ICM20948_I2C_SLV4_CTRL 0x15u        /* I2C_SLV4_EN bit 7 starts the transfer */
#define ICM20948_I2C_SLV4_DO 0x16u
#define ICM20948_I2C_SLV4_DI 0x17u
#define ICM20948_I2C_SLV_RNW 0x80u
#define ICM20948_I2C_SLV_EN 0x80u

/* The AK09916 (its datasheet's register map), at I2C address 0x0C on the auxiliary bus.
 * Data registers are little-endian int16 at 0.15 uT per count; its Y and Z axes point opposite
 * to the accelerometer's and gyroscope's (DS-000189, "Orientation of axes of sensitivity"). */
#define AK09916_I2C_ADDRESS 0x0Cu
#define AK09916_WIA2 0x01u
#define AK09916_WIA2_VALUE 0x09u
#define AK09916_HXL 0x11u   /* HXL HXH HYL HYH HZL HZH, then TMPS (0x17, dummy) and ST2 */
#define AK09916_ST2 0x18u   /* reading it ends a data read (HOFL bit 3: magnetic overflow) */
#define AK09916_CNTL2 0x31u /* MODE 4:0 */
#define AK09916_CNTL2_CONTINUOUS_100HZ 0x08u /* continuous measurement mode 4 */
#define AK09916_CNTL3 0x32u
#define AK09916_CNTL3_SRST 0x01u
#define AK09916_READ_BYTES (AK09916_ST2 - AK09916_HXL + 1u) /* 8: HXL .. ST2 */

#endif
