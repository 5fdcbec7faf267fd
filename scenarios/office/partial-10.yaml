format: mllm-search.scenario/1
id: office-partial-10
title: The CEO's assistant sets up the investor lunch
environment: office
schedule_type: partial
start_time: "11:30"
time_limit_min: 45
robot_start: {region: cubicles_east}
query: >-
  Find Laura Bianchi, the CEO's executive assistant in a cream blouse with a clipboard, and tell
  her the florist is at the back entrance. She is preparing the room for the CEO's 12:30 lunch
  meeting.
target:
  name: Laura Bianchi
  appearance: {role: assistant, clothing: cream blouse, accessories: [clipboard]}
  itinerary:
    - {region: executive_office, from: "08:30", to: "11:05", activity: CEO correspondence, near: desk}
    - {region: conference_room, from: "11:10", to: "12:40", activity: setting up the investor lunch, near: table}
    - {region: executive_office, from: "12:45", to: "14:00", activity: CEO correspondence, near: desk}
user_schedule:
  - "08:30-11:00 CEO correspondence at her desk in the Executive Office"
  - "12:30-14:00 back at her desk in the Executive Office"
database:
  - "Conference Room booked 12:30-14:00 by Margaret Okafor: investor lunch (8 guests)."
  - "Catering order #231: investor lunch, delivered to the Conference Room at 11:15; set-up by Laura Bianchi."
  - "Cafeteria: table 2 reserved 12:30-13:30 by Mark Stein (team lunch)."
  - "Reception: the florist is expected around 11:30."
distractors:
  - name: Margaret Okafor
    appearance: {role: executive, clothing: navy suit, accessories: [pearl necklace]}
    itinerary:
      - {region: executive_office, from: "09:00", to: "12:25", activity: calls, near: desk}
      - {region: conference_room, from: "12:29", to: "14:00", activity: investor lunch, near: chair}
  - name: Mia Hoffmann
    appearance: {role: assistant, clothing: cream blouse}
    itinerary:
      - {region: private_offices, from: "10:00", to: "12:30", activity: filing, near: desk}
  - name: Maria Lopez
    appearance: {role: caterer, clothing: white chef jacket, accessories: [apron]}
    itinerary:
      - {region: conference_room, from: "11:15", to: "12:10", activity: laying out the food, near: table}
      - {region: back_lobby, from: "12:14", to: "12:30", activity: leaving, near: door}
rationale: >-
  The schedule has a gap 11:00-12:30. The query says she is preparing the room for the 12:30 lunch,
  the booking puts that lunch in the Conference Room, and the catering order names her for the
  set-up there, so at 11:30 Laura is in the Conference Room (until 12:40). Mia Hoffmann wears the
  same cream blouse without a clipboard.
