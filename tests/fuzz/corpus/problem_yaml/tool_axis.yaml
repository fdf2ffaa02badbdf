poses:
  - {t: 0, position: [0.5, 0, 0.3], axis: [0, 0, -1]}
  - {t: 2, position: [0.6, 0.1, 0.3], axis: [0.5, 0, -0.8660254037844386]}
  - {t: 3, position: [0.6, 0.2, 0.3], quaternion: [1, 0, 0, 0]}
profile: tool-axis
