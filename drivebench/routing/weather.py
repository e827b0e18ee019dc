"""Longest6 weathers (6) and daylights (6), as CARLA WeatherParameters."""
from __future__ import annotations

from dataclasses import dataclass

# cloudiness, precipitation, precipitation_deposits, wind_intensity (values of the Longest6 route file)
WEATHERS = {
    "Cloudy": (80.0, 0.0, 0.0, 0.35), "Wet": (20.0, 0.0, 50.0, 0.35), "MidRain": (80.0, 30.0, 50.0, 0.40),
    "WetCloudy": (90.0, 0.0, 50.0, 0.35), "HardRain": (90.0, 60.0, 100.0, 1.00), "SoftRain": (90.0, 15.0, 50.0, 0.35),
}
DAYLIGHTS = {"Night": -80.0, "Twilight": 0.0, "Dawn": 5.0, "Morning": 35.0, "Noon": 75.0, "Sunset": 15.0}  # sun altitude [deg]


@dataclass(frozen=True)
class Weather:
    weather: str                # one of WEATHERS
    daylight: str               # one of DAYLIGHTS
    sun_azimuth_angle: float = 90.0  # [deg]

    def __post_init__(self) -> None:
        if self.weather not in WEATHERS:
            raise ValueError(f"unknown weather {self.weather!r}; expected one of {', '.join(WEATHERS)}")
        if self.daylight not in DAYLIGHTS:
            raise ValueError(f"unknown daylight {self.daylight!r}; expected one of {', '.join(DAYLIGHTS)}")

    @property
    def id(self) -> str:
        return f"{self.weather}{self.daylight}"

    def attributes(self) -> dict[str, str]:
        """The CARLA route-file weather element's attributes."""
        cloud, rain, deposits, wind = WEATHERS[self.weather]
        values = {"cloudiness": cloud, "precipitation": rain, "precipitation_deposits": deposits,
                  "wind_intensity": wind, "sun_azimuth_angle": self.sun_azimuth_angle,
                  "sun_altitude_angle": DAYLIGHTS[self.daylight], "fog_density": 0.0, "fog_distance": 0.0,
                  "fog_falloff": 0.0, "wetness": 0.0}
        return {"id": self.id, **{k: f"{v:.6f}" for k, v in values.items()}}

    @classmethod
    def from_id(cls, ident: str, sun_azimuth_angle: float = 90.0) -> "Weather":
        for w in sorted(WEATHERS, key=len, reverse=True):  # "WetCloudy" before "Wet"
            if ident.startswith(w) and ident[len(w):] in DAYLIGHTS:
                return cls(w, ident[len(w):], sun_azimuth_angle)
        raise ValueError(f"weather id {ident!r} is not <weather><daylight> from "
                         f"{sorted(WEATHERS)} x {sorted(DAYLIGHTS)}")
