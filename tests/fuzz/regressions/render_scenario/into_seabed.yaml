seabed: {slope_deg: 30}
trajectory: {speed_m_s: 10, angle_deg: 180, frames: 50}
