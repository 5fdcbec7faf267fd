format: mllm-search.scenario/1
id: office-none-07
title: A fire warden walks his zone for the extinguisher check
environment: office
schedule_type: none
start_time: "14:55"
time_limit_min: 45
robot_start: {region: cafeteria}
query: >-
  Find Hugo Lambert, the fire warden for the west zone, a man in an orange hi-vis vest with a
  clipboard; the fire safety officer needs his extinguisher checklist signed before 15:30.
target:
  name: Hugo Lambert
  appearance: {role: fire warden, clothing: orange hi-vis vest, accessories: [clipboard]}
  itinerary:
    - {region: cubicles_west, from: "14:30", to: "14:46", activity: checking extinguishers, near: desk}
    - {region: executive_office, from: "14:50", to: "15:08", activity: checking the extinguisher, near: refrigerator}
    - {region: private_offices, from: "15:12", to: "15:30", activity: checking extinguishers, near: desk}
    - {region: cubicles_west, from: "15:34", to: "17:00", activity: desk work, near: desk}
database:
  - "Fire safety: quarterly extinguisher check today 14:30-15:30; wardens walk their zones. West zone (Staff Kitchen, West Cubicles, Executive Office, Private Offices): Hugo Lambert. East zone (Open Cubicles, Cafeteria, Conference Room): Sara Quinn."
  - "Extinguisher checklist progress 14:48 (west zone): Staff Kitchen done, West Cubicles done, Executive Office next, then the Private Offices."
  - "Extinguisher checklist progress 14:50 (east zone): Cafeteria done, Open Cubicles in progress."
  - "Reception: the lift inspection certificate was renewed today."
distractors:
  - name: Sara Quinn
    appearance: {role: fire warden, clothing: orange hi-vis vest, accessories: [radio]}
    itinerary:
      - {region: open_cubicles, from: "14:45", to: "15:10", activity: checking extinguishers, near: desk}
      - {region: conference_room, from: "15:14", to: "15:30", activity: checking extinguishers, near: whiteboard}
  - name: Margaret Okafor
    appearance: {role: executive, clothing: navy suit, accessories: [pearl necklace]}
    itinerary:
      - {region: executive_office, from: "14:00", to: "16:00", activity: calls, near: desk}
  - name: Tom Reyes
    appearance: {role: fire warden, clothing: orange hi-vis vest}
    itinerary:
      - {region: staff_kitchen, from: "14:40", to: "15:30", activity: coffee after the drill briefing, near: coffee machine}
rationale: >-
  No schedule, but the west-zone checklist says the Staff Kitchen and West Cubicles are done and
  the Executive Office is next, then the Private Offices, so at 14:55 Hugo is most likely in the
  Executive Office and from about 15:10 in the Private Offices next door. The robot starts far
  away in the Cafeteria next to the east-zone warden Sara Quinn, who wears the same vest with a
  radio instead of a clipboard; Tom Reyes in the Staff Kitchen wears the vest without a clipboard.
