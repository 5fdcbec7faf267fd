format: mllm-search.scenario/1
id: office-partial-02
title: The sales director spends the morning on a pipeline review with the CEO
environment: office
schedule_type: partial
start_time: "10:30"
time_limit_min: 45
robot_start: {region: staff_kitchen}
query: >-
  Find Julia Novak, the sales director in a cobalt blue dress with gold earrings, and give her
  the customer contract that needs her initials.
target:
  name: Julia Novak
  appearance: {role: director, clothing: cobalt blue dress, accessories: [gold earrings]}
  itinerary:
    - {region: private_offices, from: "08:30", to: "09:25", activity: email, near: desk}
    - {region: executive_office, from: "09:30", to: "12:00", activity: pipeline review with the CEO, near: chair}
    - {region: cafeteria, from: "12:58", to: "14:00", activity: client lunch, near: table}
user_schedule:
  - "08:30-09:00 email in the Private Offices"
  - "13:00-14:00 lunch with a client in the Cafeteria"
  - "14:00-17:00 client calls in the Private Offices"
database:
  - "CEO calendar (Margaret Okafor) 09:30-12:00: quarterly pipeline review with Julia Novak, in the Executive Office."
  - "South Meeting Rooms booked 10:00-11:00 by Mark Stein (sales): forecasting call."
  - "Cafeteria table 4 reserved 13:00-14:00 for Julia Novak and a guest."
  - "IT notice: VPN maintenance tonight 22:00-23:00."
distractors:
  - name: Margaret Okafor
    appearance: {role: executive, clothing: navy suit, accessories: [pearl necklace]}
    itinerary:
      - {region: executive_office, from: "09:00", to: "12:00", activity: pipeline review, near: desk}
  - name: Sonia Reyes
    appearance: {role: director, clothing: cobalt blue dress}
    itinerary:
      - {region: private_offices, from: "09:00", to: "12:00", activity: calls, near: desk}
  - name: Mark Stein
    appearance: {role: manager, clothing: blue shirt}
    itinerary:
      - {region: meeting_rooms_south, from: "09:55", to: "11:00", activity: forecasting call}
  - name: Tom Reyes
    appearance: {role: engineer, clothing: grey sweater}
    itinerary:
      - {region: staff_kitchen, from: "10:15", to: "10:45", activity: coffee, near: sofa}
      - {region: cubicles_west, from: "10:48", to: "12:00", activity: desk work, near: desk}
rationale: >-
  Incomplete schedule: nothing is known 09:00-13:00. The CEO's calendar fills the gap with a
  pipeline review with Julia in the Executive Office 09:30-12:00, so at 10:30 she is there. The
  sales booking in the South Meeting Rooms is Mark Stein's. Sonia Reyes, in the Private Offices
  where Julia's schedule starts, wears the same cobalt dress without gold earrings.
