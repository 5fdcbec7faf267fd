format: mllm-search.scenario/1
id: office-shifted-08
title: The auditors move out of a south meeting room with a broken air conditioner
environment: office
schedule_type: shifted
start_time: "09:30"
time_limit_min: 45
robot_start: {region: meeting_rooms_south}
query: >-
  Find Victor Lang, the external auditor in a dark grey suit with a red tie, and give him the
  bank statements he asked for.
target:
  name: Victor Lang
  appearance: {role: auditor, clothing: dark grey suit, accessories: [red tie]}
  itinerary:
    - {region: meeting_rooms_south, from: "08:45", to: "09:05", activity: setting up before the move}
    - {region: private_offices, from: "09:10", to: "12:00", activity: audit work, near: desk}
    - {region: cafeteria, from: "12:05", to: "13:00", activity: lunch, near: table}
user_schedule:
  - "09:00-12:00 audit fieldwork in the South Meeting Rooms"
  - "12:00-13:00 lunch in the Cafeteria"
  - "13:00-16:00 audit fieldwork in the South Meeting Rooms"
database:
  - "09:02 Facilities: the air conditioning in the South Meeting Rooms failed; the rooms are closed until repaired (expected tomorrow)."
  - "09:06 Facilities: the external audit team (Victor Lang, Irina Popa) is relocated to the vacant office in the Private Offices for the rest of the day."
  - "Visitor log 08:40: Victor Lang and Irina Popa (auditors) signed in, host David Chen."
  - "Conference Room booked 09:00-10:00 by Sofia Lindqvist: agency briefing."
distractors:
  - name: Irina Popa
    appearance: {role: auditor, clothing: dark grey suit}
    itinerary:
      - {region: private_offices, from: "09:10", to: "09:40", activity: audit work, near: chair}
      - {region: cubicles_east, from: "09:44", to: "10:30", activity: interviewing the accounts team, near: desk}
  - name: David Chen
    appearance: {role: manager, clothing: beige sweater, accessories: [glasses]}
    itinerary:
      - {region: cubicles_east, from: "09:00", to: "10:30", activity: month-end close, near: desk}
  - name: Paul Young
    appearance: {role: consultant, clothing: dark grey suit, accessories: [blue tie]}
    itinerary:
      - {region: conference_room, from: "09:00", to: "10:00", activity: agency briefing, near: chair}
  - name: Bruno Silva
    appearance: {role: maintenance technician, clothing: dark blue overalls, accessories: [tool belt]}
    itinerary:
      - {region: meeting_rooms_south, from: "09:15", to: "10:30", activity: inspecting the air conditioner}
rationale: >-
  The schedule says audit fieldwork in the South Meeting Rooms, but the air conditioning failed
  and facilities moved the auditors to the vacant Private Offices room at 09:06, so at 09:30
  Victor works there. The robot starts in the closed South Meeting Rooms. Irina Popa wears the
  same dark grey suit without a tie; Paul Young has a blue tie instead of a red one.
