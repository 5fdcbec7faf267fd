format: mllm-search.scenario/1
id: office-shifted-03
title: A fire drill sends the accountant to the roll call at the back entrance
environment: office
schedule_type: shifted
start_time: "10:40"
time_limit_min: 45
robot_start: {region: executive_office}
query: >-
  Find Priya Sharma, the accountant in a mustard sweater with glasses, and ask her to approve the
  expense report before noon.
target:
  name: Priya Sharma
  appearance: {role: accountant, clothing: mustard sweater, accessories: [glasses]}
  itinerary:
    - {region: cubicles_east, from: "09:00", to: "10:30", activity: desk work, near: desk}
    - {region: back_lobby, from: "10:34", to: "10:55", activity: fire drill roll call, near: reception desk}
    - {region: cubicles_east, from: "10:59", to: "12:00", activity: desk work, near: desk}
user_schedule:
  - "09:00-12:00 month-end reconciliation at her desk in the East Cubicles"
  - "12:00-13:00 lunch in the Cafeteria"
database:
  - "Fire drill today 10:30-10:50: everyone leaves their desks; the roll call for the East and West Cubicles is taken at the Back Lobby reception desk."
  - "Fire warden list: Priya Sharma is the fire warden for the East Cubicles and stays at the roll call until everyone is counted (usually until 10:55)."
  - "Conference Room booked 10:00-11:00 by Lucas Moreau: vendor demo (exempt from the drill)."
  - "Cafeteria: lunch service starts at 11:45."
distractors:
  - name: Olga Ivanova
    appearance: {role: accountant, clothing: mustard sweater}
    itinerary:
      - {region: back_lobby, from: "10:33", to: "10:50", activity: fire drill roll call, near: chair}
      - {region: cubicles_west, from: "10:55", to: "12:00", activity: desk work, near: desk}
  - name: Henrik Olsen
    appearance: {role: manager, clothing: beige sweater}
    itinerary:
      - {region: back_lobby, from: "10:32", to: "10:50", activity: fire drill roll call, near: trash can}
      - {region: cubicles_east, from: "10:54", to: "12:00", activity: desk work, near: desk}
  - name: Lucas Moreau
    appearance: {role: engineer, clothing: navy polo shirt, accessories: [laptop]}
    itinerary:
      - {region: conference_room, from: "10:00", to: "11:00", activity: vendor demo, near: table}
  - name: Ben Ortiz
    appearance: {role: security guard, clothing: black uniform, accessories: [radio]}
    itinerary:
      - {region: back_lobby, from: "10:00", to: "12:00", activity: counting staff at the drill, near: door}
rationale: >-
  Her schedule says desk work in the East Cubicles, but the 10:30-10:50 fire drill takes everyone
  to the roll call at the Back Lobby, and as East Cubicles fire warden Priya stays there until
  about 10:55 before going back to her desk. Olga Ivanova wears the same mustard sweater but no
  glasses.
